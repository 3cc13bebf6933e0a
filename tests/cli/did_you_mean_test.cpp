// Misspelt names in MTL constraints and Golog programs: the error stays at
// the name's file:line:column and says which known name is closest; an
// empty constraint file is a warning naming it.

#include <gtest/gtest.h>

#include <vector>

#include "support/examples.hpp"
#include "support/run_command.hpp"

namespace {

using namespace gotiga::testing;

// Exit 2 with an error at `position` saying `what`.
void expect_error(const std::string& args, const std::string& position, const std::string& what) {
  auto r = run_gotiga(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err << r.out;
  EXPECT_NE(r.err.find(position + ": error: " + what), std::string::npos) << r.err;
}

std::string synth_with(const std::string& mtl) {
  return "synth --program '" + carrier_bot_program + "' --platform '" + carrier_bot_arm +
         "' --constraints '" + mtl + "'";
}

// The carrier bot's program with `from` replaced by `to` (the first occurrence).
std::string program_with(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(carrier_bot_program);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return write_temp(name, text);
}

}  // namespace

TEST(DidYouMean, MisspeltAtomsInConstraints) {
  const std::string fluent = write_temp("dym_fluent.mtl", "c: G !Holdng(o1)\n");
  expect_error(synth_with(fluent), fluent + ":1:7",
               "'Holdng' is not a fluent of the program (did you mean 'Holding'?)");
  const std::string occ = write_temp("dym_occ.mtl", "c: G !occ(e_pik(o1))\n");
  expect_error(synth_with(occ), occ + ":1:11", "'e_pik' is not an action of the program");
  EXPECT_NE(run_gotiga(synth_with(occ)).err.find("(did you mean 'e_pick'?)"), std::string::npos);
  const std::string perf = write_temp("dym_perf.mtl", "c: G !Perf(gotoo(m1, m2))\n");
  expect_error(synth_with(perf), perf + ":1:12",
               "'gotoo' is not a durative action of the program (Perf needs one) (did you mean 'goto'?)");
  // A bare name is a rigid fluent without arguments or a platform global.
  const std::string global = write_temp("dym_global.mtl", "c: G (Calibratd -> true)\n");
  expect_error(synth_with(global), global + ":1:7",
               "'Calibratd' is neither a fluent of the program nor a global variable of a platform "
               "(did you mean 'Calibrated'?)");
  expect_error(
      "mtl '" + global + "' --program '" + carrier_bot_program + "' --platform '" + carrier_bot_arm + "'",
      global + ":1:7", "'Calibratd' is neither a fluent of the program nor a global of the platform");
  EXPECT_NE(run_gotiga("mtl '" + global + "' --program '" + carrier_bot_program + "' --platform '" +
                       carrier_bot_arm + "'")
                .err.find("(did you mean 'Calibrated'?)"),
            std::string::npos);
  // Nothing close: no suggestion.
  const std::string far = write_temp("dym_far.mtl", "c: G !Zebra(o1)\n");
  auto r = run_gotiga(synth_with(far));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
}

TEST(DidYouMean, MisspeltNamesInGologPrograms) {
  struct Case {
    std::string from, to, position, what;
  };
  const std::vector<Case> cases = {
      {"test(RAt(l_r));", "test(RAtt(l_r));", ":65:14",
       "unknown fluent or function `RAtt` (did you mean `RAt`?)"},
      {"start(goto(l_r, l_o));", "start(gotp(l_r, l_o));", ":69:19",
       "unknown action `gotp` in `start(...)` (did you mean `goto`?)"},
      {"Perf(pick(o)))", "Perf(pikc(o)))", ":35:30",
       "unknown action `pikc` in `Perf(...)` (did you mean `pick`?)"},
      {"            end(pick(o));\n", "            end(pick(o));\n            mian();\n", ":73:13",
       "unknown action or procedure `mian` (did you mean `main`?)"},
      {"    idle() & exists", "    idel() & exists", ":54:5",
       "unknown fluent or function `idel` (did you mean `idle`?)"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string program =
        program_with("dym_" + std::to_string(i) + ".golog", cases[i].from, cases[i].to);
    expect_error("golog '" + program + "'", program + cases[i].position, cases[i].what);
  }
}

TEST(DidYouMean, AnEmptyConstraintFileIsAWarningNamingIt) {
  const std::string empty = write_temp("dym_empty.mtl", "// nothing yet\n\n   \n");
  auto mtl = run_gotiga("mtl '" + empty + "'");
  EXPECT_EQ(mtl.exit_code, 0) << mtl.err << mtl.out;
  EXPECT_NE(mtl.err.find(empty + ": warning: no constraint in this file"), std::string::npos) << mtl.err;
  auto synth = run_gotiga(synth_with(empty));
  EXPECT_EQ(synth.exit_code, 0) << synth.err << synth.out;
  EXPECT_NE(synth.err.find(empty + ": warning: no constraint in this file"), std::string::npos) << synth.err;
}
