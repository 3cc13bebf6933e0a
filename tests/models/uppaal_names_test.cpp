// The names UPPAAL's own parser (libutap) refuses as identifiers: every
// generator renames or refuses them, so the list must be complete and sorted.
#include <gtest/gtest.h>

#include "gotiga/models/uppaal_names.hpp"

namespace gotiga::models {
namespace {

TEST(UppaalNames, WordsLibutapRefusesAreReserved) {
  // Each of these gives "$syntax_error: $unexpected T_..." in libutap as `int WORD;`.
  for (const char* w : {"xor", "string", "dynamic", "spawn", "exit", "location", "query", "clock", "chan",
                        "urgent", "broadcast", "commit", "sqrt", "Pmax", "abs", "while"})
    EXPECT_TRUE(is_uppaal_reserved_word(w)) << w;
}

TEST(UppaalNames, OrdinaryNamesAreNot) {
  for (const char* w : {"x", "Arm", "locations", "query1", "before", "after", "Location", "exits", ""})
    EXPECT_FALSE(is_uppaal_reserved_word(w)) << w;
}

TEST(UppaalNames, Identifiers) {
  EXPECT_TRUE(is_uppaal_identifier("_a1"));
  EXPECT_FALSE(is_uppaal_identifier("1a"));
  EXPECT_FALSE(is_uppaal_identifier(""));
  EXPECT_FALSE(is_uppaal_identifier("a-b"));
}

}  // namespace
}  // namespace gotiga::models
