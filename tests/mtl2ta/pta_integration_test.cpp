// The carrier bot's observers composed with the PTA that golog/ builds from
// examples/carrier-bot/program.golog: the atoms name the PTA's globals
// (docs/program-interface.md), the composed network type-checks, and the
// model checker sees the constraints behave as expected on the program alone.
#include <gtest/gtest.h>

#include "gotiga/golog/checker.hpp"
#include "gotiga/golog/pta.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/synthesis/vocabulary.hpp"
#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

const std::string example = std::string(GOTIGA_SOURCE_DIR) + "/examples/carrier-bot/";

bool satisfied(const models::Network& n, const std::string& query) {
  models::Diagnostics d;
  auto system = models::language::check_network(n, d);
  EXPECT_FALSE(d.has_errors()) << d.all().front().format();
  models::Query q;
  q.formula.text = query;
  auto checked = models::language::check_queries(system, {q}, d);
  EXPECT_FALSE(d.has_errors()) << d.all().front().format();
  solver::CheckOptions options;
  options.want_trace = false;
  return solver::check_query(system, checked.at(0), options).verdict == solver::Verdict::satisfied;
}

TEST(PtaIntegration, CarrierBotObserversReadThePtaGlobals) {
  models::Diagnostics d;
  golog::CheckedProgram program = golog::load_program_file(example + "program.golog", d);
  golog::PtaResult pta = golog::translate(program, {}, d);
  ASSERT_FALSE(d.has_errors());
  auto constraints = ground_all(parse_constraint_file(example + "constraints.mtl", d),
                                synthesis::mtl_vocabulary(*program.theory), d);
  ObserverSet set = compile_observers(constraints, d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();

  // Without a platform: the arm's booleans stand still (never calibrated, never calibrating);
  // `gt` measures total time.
  models::Network n = pta.network;
  n.declarations.text += "\nbool Calibrated = false;\nbool Calibrating = false;\nclock gt;\n";
  compose_observers(n, set, d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();

  // Eq. 11 can never be violated (never calibrating). Eq. 10 (pointwise): every step
  // before s_pick(o1) is an uncalibrated position, so the pick is allowed only more
  // than 10 after the last of them (e_goto). The drive takes at least 2 and the
  // pick at least 1 (program.golog): finishing needs more than 13 time units.
  EXPECT_FALSE(satisfied(n, "E<> obs_calibrate_where_spacious_violated"));
  EXPECT_TRUE(satisfied(n, "E<> obs_no_uncalibrated_pick_violated"));
  std::string ok = "program_final && " + set.settled_predicate() + " && !(" + set.error_predicate() + ")";
  EXPECT_TRUE(satisfied(n, "E<> (" + ok + ")"));
  EXPECT_FALSE(satisfied(n, "E<> (" + ok + " && gt <= 13)"));
  EXPECT_TRUE(satisfied(n, "E<> (" + ok + " && gt <= 14)"));

  // With the arm calibrated from the start, no run violates anything and the program can finish.
  models::Network calibrated = pta.network;
  calibrated.declarations.text += "\nbool Calibrated = true;\nbool Calibrating = false;\n";
  compose_observers(calibrated, set, d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_FALSE(satisfied(calibrated, "E<> (" + set.error_predicate() + ")"));
  EXPECT_TRUE(satisfied(calibrated, "E<> (program_final && " + set.settled_predicate() + ")"));
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
