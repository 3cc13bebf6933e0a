// The structured edit layer (declaration_edit.hpp): the system section read
// by the parser, renaming through tokens, processes added to the system line.
#include "gotiga/models/declaration_edit.hpp"

#include <gtest/gtest.h>

#include "language_test_support.hpp"

using namespace gotiga::models;
using gotiga::models::test::text;

namespace {

Network with_system(const std::string& globals, const std::string& system) {
  Network n;
  n.declarations = text(globals);
  n.system = text(system, "/nta/system");
  return n;
}

}  // namespace

TEST(DeclarationEdit, RenamingSkipsCommentsStringsAndLongerNames) {
  const std::string before =
      "// Arm is the robot arm\nArm2 = Arm(1); /* Arm */ Arm_x = Arm(2);\nsystem Arm2, Arm_x, Arm;";
  EXPECT_EQ(
      renamed(before, "Arm", "Arm_2"),
      "// Arm is the robot arm\nArm2 = Arm_2(1); /* Arm */ Arm_x = Arm_2(2);\nsystem Arm2, Arm_x, Arm_2;");
  EXPECT_EQ(renamed("s = \"Arm\"; t = Arm;", "Arm", "B"), "s = \"Arm\"; t = B;");
  // A member name names something inside what precedes it (a location P.Arm), not the template.
  EXPECT_EQ(renamed("Arm.Arm && P.Arm", "Arm", "B"), "B.Arm && P.Arm");
}

TEST(DeclarationEdit, RenamingMarksTheTextModifiedOnlyWhenItChanges) {
  Text t = text("system A; // Arm");
  rename(t, "Arm", "B");
  EXPECT_FALSE(t.modified);
  EXPECT_EQ(t.text, "system A; // Arm");
  rename(t, "A", "B");
  EXPECT_TRUE(t.modified);
  EXPECT_EQ(t.text, "system B; // Arm");
}

TEST(DeclarationEdit, SystemLineWithPriorities) {
  Diagnostics d;
  const SystemSection s = read_system_section(with_system("", "system A < B, C;"), d);
  ASSERT_FALSE(d.has_errors());
  ASSERT_TRUE(s.system_line);
  ASSERT_EQ(s.system_line->levels.size(), 2u);
  EXPECT_TRUE(s.has_priorities());
  EXPECT_EQ(s.processes(), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(system_line_text({{"A"}, {"B", "C"}}), "system A < B, C;");

  Text system = text("system A < B, C;", "/nta/system");
  ASSERT_TRUE(add_processes(system, s, {"Obs1", "Obs2"}));
  EXPECT_EQ(system.text, "system A < B, C, Obs1, Obs2;");  // the last (highest) class; priorities kept
  EXPECT_TRUE(system.modified);
}

TEST(DeclarationEdit, PartialInstantiationsWithParameters) {
  Diagnostics d;
  const Network n = with_system("typedef int[0,2] id_t;",
                                "P(const id_t i) = T(i, 2);\nQ = T(0, 1); R := U();\nsystem P, Q, R, V;");
  const SystemSection s = read_system_section(n, d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  ASSERT_EQ(s.instantiations.size(), 3u);
  const auto* p = s.instantiation("P");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->template_name, "T");
  ASSERT_EQ(p->parameters.size(), 1u);
  EXPECT_EQ(p->parameters[0].name, "i");
  EXPECT_EQ(p->arguments.size(), 2u);
  EXPECT_EQ(n.system.text.substr(p->begin, p->end - p->begin), "P(const id_t i) = T(i, 2);");
  EXPECT_EQ(s.template_of("Q"), "T");
  EXPECT_EQ(s.template_of("R"), "U");  // `:=` instantiates too
  EXPECT_EQ(s.template_of("V"), "V");  // a template listed directly
  EXPECT_EQ(s.instantiation("V"), nullptr);
  EXPECT_FALSE(s.has_priorities());
}

TEST(DeclarationEdit, SystemLineSpreadOverLinesWithComments) {
  Diagnostics d;
  const std::string system =
      "// system Fake;\nA = T(); /* system Other; */\nsystem A, // the arm\n  B /* the base */,\n  C\n;\n"
      "// after";
  const Network n = with_system("", system);
  const SystemSection s = read_system_section(n, d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_EQ(s.processes(), (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(without_system_line(n.system, s), "// system Fake;\nA = T(); /* system Other; */\n\n// after");
  Text edited = n.system;
  ASSERT_TRUE(add_processes(edited, s, {"Obs"}));
  EXPECT_EQ(
      edited.text,
      "// system Fake;\nA = T(); /* system Other; */\nsystem A, // the arm\n  B /* the base */,\n  C\n, "
      "Obs;\n// after");
  Diagnostics again;
  EXPECT_EQ(read_system_section(with_system("", edited.text), again).processes(),
            (std::vector<std::string>{"A", "B", "C", "Obs"}));
  EXPECT_FALSE(again.has_errors());
}

TEST(DeclarationEdit, NoSystemLine) {
  Diagnostics d;
  const Network n = with_system("", "// system A;\nP = T();");
  const SystemSection s = read_system_section(n, d);
  EXPECT_FALSE(s.system_line);
  EXPECT_TRUE(s.processes().empty());
  Text system = n.system;
  EXPECT_FALSE(add_processes(system, s, {"Obs"}));
  EXPECT_EQ(system.text, n.system.text);
  EXPECT_FALSE(system.modified);
}

TEST(DeclarationEdit, MemberReferencesOutsideComments) {
  const std::string guard = "Arm . Up && /* Arm.Down */ s.f.g && !Base.Idle // Arm.Left";
  const auto refs = member_references(guard);
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0].base, "Arm");
  EXPECT_EQ(refs[0].member, "Up");
  EXPECT_EQ(refs[1].base, "s");  // in a.b.c only a.b
  EXPECT_EQ(refs[1].member, "f");
  EXPECT_EQ(refs[2].base, "Base");
  EXPECT_EQ(with_member_replaced(guard, "Arm", "Up", "at_Arm_Up"),
            "at_Arm_Up && /* Arm.Down */ s.f.g && !Base.Idle // Arm.Left");
  EXPECT_EQ(with_member_replaced("Arm2.Up || Arm.Upper", "Arm", "Up", "v"), "Arm2.Up || Arm.Upper");
}

TEST(DeclarationEdit, DeclaredNamesIgnoreComments) {
  language::TypeNames types;
  const auto names =
      declared_names(text("// int ghost;\nint a[2]; const int N = 3; typedef int[0,N] id_t; id_t who;\n"
                          "bool ok() { return true; } /* clock phantom; */"),
                     language::DeclarationContext::global, types);
  std::vector<std::string> plain;
  for (const auto& n : names) plain.push_back(n.name);
  EXPECT_EQ(plain, (std::vector<std::string>{"a", "N", "id_t", "who", "ok"}));
  EXPECT_TRUE(types.count("id_t"));
}
