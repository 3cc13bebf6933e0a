// Names the synthesis generates never collide with the user's: a platform
// that declares a name the program generates, or uses a prefix of gotiga's
// generated names (observers, their re-check, the controller), is refused
// once, at its own declaration; a template named like an earlier input's
// global gives way (renamed, with a warning).

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <utility>
#include <vector>

#include "support/examples.hpp"
#include "support/run_command.hpp"

namespace {

using namespace gotiga::testing;
const std::string& program = carrier_bot_program;

// The arm with each `from` replaced by its `to` (every occurrence).
std::string arm_with(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = slurp(carrier_bot_arm);
  for (const auto& [from, to] : edits)
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  return write_temp(name, text);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Exit 2 with exactly one error, at `position`, saying `what`.
void expect_one_error(const std::string& args, const std::string& position, const std::string& what) {
  auto r = run_gotiga(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err << r.out;
  EXPECT_EQ(count(r.err, "error: "), 1u) << r.err;
  EXPECT_NE(r.err.find(position + ": error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

}  // namespace

// A platform template named like a constraint's observer replaced that
// observer (the verdict was the platform's); the name is reserved.
TEST(SynthNames, ATemplateNamedLikeAnObserverIsRefused) {
  const std::string mtl = write_temp("never_hold.mtl", "never_hold: G !Holding(o1)\n");
  const std::string platform =
      arm_with("obs_arm.xml", {{">Arm<", ">Obs_never_hold<"}, {"system Arm;", "system Obs_never_hold;"}});
  expect_one_error(
      "synth --program '" + program + "' --platform '" + platform + "' --constraints '" + mtl + "'",
      platform + ":11:21", "template 'Obs_never_hold' begins with Obs_, which is reserved");
}

TEST(SynthNames, GlobalsTheProgramGeneratesAreRefusedAtTheDeclaration) {
  struct Case {
    std::string declaration, name;
    int column;
  };
  for (const Case& c : std::vector<Case>{{"int m1;", "m1", 5},
                                         {"typedef int[0,1] Location;", "Location", 18},
                                         {"const int ACT_NONE = 0;", "ACT_NONE", 11},
                                         {"bool Spacious;", "Spacious", 6},
                                         {"int program_action;", "program_action", 5},
                                         {"bool Perf_pick[1];", "Perf_pick", 6}}) {
    const std::string platform =
        arm_with("decl_" + c.name + ".xml",
                 {{"bool Calibrated = false;", "bool Calibrated = false;\n" + c.declaration}});
    expect_one_error("synth --program '" + program + "' --platform '" + platform + "'",
                     platform + ":10:" + std::to_string(c.column),
                     "the platform declares '" + c.name + "', which the program declares too");
  }
  const std::string named =
      arm_with("decl_Program.xml", {{"bool Calibrated = false;", "bool Calibrated = false;\nbool Program;"}});
  expect_one_error("synth --program '" + program + "' --platform '" + named + "'", named + ":10:6",
                   "'Program', which is the name of a template or process of an earlier input");
}

TEST(SynthNames, ReservedPrefixesAreRefusedWherever) {
  const std::string cases[][3] = {
      {"bool Calibrated = false;", "bool Calibrated = false;\nint obs_turn;",
       "the name 'obs_turn' begins with obs_"},
      {"bool Calibrated = false;", "bool Calibrated = false;\nint chk_x;",
       "the name 'chk_x' begins with chk_"},
      {"bool Calibrated = false;", "bool Calibrated = false;\nint gotiga_moved;",
       "the name 'gotiga_moved' begins with gotiga_"},
      {"clock c;", "clock c, obs_x1;", "the name 'obs_x1' begins with obs_"},
      {">calibrated<", ">gotiga_calibrated<", "the location 'gotiga_calibrated' begins with gotiga_"},
      {"system Arm;", "Obs_arm = Arm();\nsystem Obs_arm;", "the name 'Obs_arm' begins with Obs_"},
      {"id=\"arm2\"", "id=\"obs_split_Arm_1\"", "the location id 'obs_split_Arm_1' begins with obs_"},
  };
  int k = 0;
  for (const auto& c : cases) {
    std::vector<std::pair<std::string, std::string>> edits = {{c[0], c[1]}};
    if (std::string(c[0]).rfind("id=", 0) == 0) edits.emplace_back("ref=\"arm2\"", "ref=\"obs_split_Arm_1\"");
    const std::string platform = arm_with("reserved_" + std::to_string(k++) + ".xml", edits);
    auto r = run_gotiga("synth --program '" + program + "' --platform '" + platform + "'");
    EXPECT_EQ(r.exit_code, 2) << c[1] << "\n" << r.err;
    EXPECT_EQ(count(r.err, "error: "), 1u) << r.err;
    EXPECT_NE(r.err.find(platform + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c[2]), std::string::npos) << r.err;
  }
}

// UPPAAL refuses a template named like a global: the platform's gives way.
TEST(SynthNames, ATemplateNamedLikeAProgramGlobalIsRenamed) {
  const std::string platform = arm_with("rat.xml", {{">Arm<", ">RAt<"}, {"system Arm;", "system RAt;"}});
  const std::string game = write_temp("rat_game.xml", "");
  auto r = run_gotiga("synth --program '" + program + "' --platform '" + platform + "' -o '" + game + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.err.find("template 'RAt' of " + platform + " is renamed 'RAt_2'"), std::string::npos) << r.err;
  EXPECT_NE(slurp(game).find(">RAt_2</name>"), std::string::npos);
  EXPECT_EQ(run_gotiga("check '" + game + "'").exit_code, 0);
}

// The rename goes through the system section's tokens: an instantiation's
// template is renamed, a longer name and the comments stay as written.
TEST(SynthNames, RenamingATemplateKeepsCommentsAndLongerNames) {
  const std::string platform = arm_with(
      "rat_instance.xml",
      {{">Arm<", ">RAt<"},
       {"system Arm;", "// RAt is the arm, RAt2 its process\nRAt2 = RAt(); /* not RAt_2 */\nsystem RAt2;"}});
  const std::string game = write_temp("rat_instance_game.xml", "");
  auto r = run_gotiga("synth --program '" + program + "' --platform '" + platform + "' -o '" + game + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string xml = slurp(game);
  EXPECT_NE(xml.find("// RAt is the arm, RAt2 its process\nRAt2 = RAt_2(); /* not RAt_2 */"),
            std::string::npos)
      << xml;
  EXPECT_EQ(run_gotiga("check '" + game + "'").exit_code, 0);
}
