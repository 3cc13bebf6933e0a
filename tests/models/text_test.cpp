#include "gotiga/models/text.hpp"

#include <gtest/gtest.h>

using gotiga::models::shell_word;

TEST(ShellWord, PlainWordsStayAndOthersAreSingleQuoted) {
  EXPECT_EQ(shell_word("examples/uppaal/robot-door.xml"), "examples/uppaal/robot-door.xml");
  EXPECT_EQ(shell_word("a_b.c-d+e=f:g,h@i%j"), "a_b.c-d+e=f:g,h@i%j");
  EXPECT_EQ(shell_word("my model.xml"), "'my model.xml'");
  EXPECT_EQ(shell_word("it's.xml"), "'it'\\''s.xml'");
  EXPECT_EQ(shell_word("$HOME;rm"), "'$HOME;rm'");
  EXPECT_EQ(shell_word(""), "''");
}
