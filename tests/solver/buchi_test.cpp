// Büchi queries (control: A[] A<> q, control: A[] (p && A<> q)) on small
// games whose answers are derived by hand, Zeno traps included: a game that
// can visit q infinitely often only while time stands still is lost.

#include "gotiga/solver/game/buchi.hpp"

#include <gtest/gtest.h>

#include "game_support.hpp"

using namespace gotiga;
using namespace gotiga::testing;
namespace game = solver::game;

namespace {

bool buchi_won(const LoadedModel& m, std::size_t k) {
  return game::solve_buchi(m.system, m.queries.at(k))->winning;
}

}  // namespace

TEST(BuchiQuery, ParsesBothForms) {
  auto m =
      one_clock_game({{"A", ""}, {"B", ""}}, {{"A", "B", "", "", "", "", true}},
                     {"control: A[] A<> P.B", "control: A[] (not P.A && A<> P.B)",
                      "control: A[] (P.x >= 0 and (P.A || P.B) and A<> P.B)", "control: A[] (P.A && P.B)"});
  ASSERT_EQ(m->queries.size(), 4u);
  EXPECT_EQ(m->queries[0].kind, lang::QueryKind::control_buchi);
  EXPECT_TRUE(m->queries[0].p.is_true());
  EXPECT_EQ(m->queries[1].kind, lang::QueryKind::control_buchi);
  EXPECT_FALSE(m->queries[1].p.is_true());
  EXPECT_EQ(m->queries[2].kind, lang::QueryKind::control_buchi);
  EXPECT_EQ(m->queries[3].kind, lang::QueryKind::control_safety);  // no A<> inside: plain safety
}

// B must be left at once (x <= 0), so q holds only at instants and the
// controller must come back again and again. A cycle that lets time pass: won.
TEST(BuchiQuery, CycleWithDelayIsWon) {
  auto m = one_clock_game({{"A", ""}, {"B", "x<=0"}},
                          {{"A", "B", "x>=1", "", "x=0", "", true}, {"B", "A", "", "", "", "", true}},
                          {"control: A[] A<> P.B"});
  EXPECT_TRUE(buchi_won(*m, 0));
}

// Zeno trap: B (left at once: x <= 0) is entered only while x == 0 and
// nothing resets x, so B can be visited infinitely often only in zero time:
// lost (a Büchi check that ignores divergence says won). Resetting x on the
// way in after a time unit makes it winnable.
TEST(BuchiQuery, WinningOnlyByStoppingTimeIsLost) {
  auto zeno = one_clock_game({{"A", ""}, {"B", "x<=0"}},
                             {{"A", "B", "x==0", "", "", "", true}, {"B", "A", "", "", "", "", true}},
                             {"control: A[] A<> P.B"});
  EXPECT_FALSE(buchi_won(*zeno, 0));
  auto with_reset = one_clock_game(
      {{"A", ""}, {"B", "x<=0"}}, {{"A", "B", "x>=1", "", "x=0", "", true}, {"B", "A", "", "", "", "", true}},
      {"control: A[] A<> P.B"});
  EXPECT_TRUE(buchi_won(*with_reset, 0));
}

// Time cannot pass at all (x <= 0 everywhere, x reset on every edge): every
// run is Zeno, lost even though B is visited on every lap.
TEST(BuchiQuery, StoppedTimeLoses) {
  auto m = one_clock_game({{"A", "x<=0"}, {"B", "x<=0"}},
                          {{"A", "B", "", "", "x=0", "", true}, {"B", "A", "", "", "x=0", "", true}},
                          {"control: A[] A<> P.B"});
  EXPECT_FALSE(buchi_won(*m, 0));
}

// The environment can leave for a sink at any moment: lost. If the sink is q
// itself and time passes there, staying is winning.
TEST(BuchiQuery, EnvironmentEscapeLoses) {
  auto m = one_clock_game({{"A", ""}, {"B", ""}, {"Sink", ""}},
                          {{"A", "B", "x>=1", "", "x=0", "", true},
                           {"B", "A", "", "", "", "", true},
                           {"A", "Sink", "", "", "", "", false}},
                          {"control: A[] A<> P.B", "control: A[] A<> (P.B || P.Sink)"});
  EXPECT_FALSE(buchi_won(*m, 0));
  EXPECT_TRUE(buchi_won(*m, 1));
}

// A forced environment edge (invariant bound) carries the run to q every two
// time units: won.
TEST(BuchiQuery, ForcedEnvironmentEdgeIsReliedOn) {
  auto m = one_clock_game({{"A", "x<=2"}, {"B", "x<=0"}},
                          {{"A", "B", "x==2", "", "x=0", "", false}, {"B", "A", "", "", "", "", true}},
                          {"control: A[] A<> P.B"});
  EXPECT_TRUE(buchi_won(*m, 0));
}

// With a stay predicate: the only cycle through B (left at once) passes Bad.
TEST(BuchiQuery, StayPredicateMustHoldForever) {
  auto m = one_clock_game({{"A", ""}, {"B", "x<=0"}, {"Bad", ""}},
                          {{"A", "B", "x>=1", "", "x=0", "", true},
                           {"B", "Bad", "", "", "", "", true},
                           {"Bad", "A", "", "", "", "", true}},
                          {"control: A[] A<> P.B", "control: A[] (not P.Bad && A<> P.B)"});
  EXPECT_TRUE(buchi_won(*m, 0));
  EXPECT_FALSE(buchi_won(*m, 1));
  // A clock bound in p: B is reached at x >= 1, but p demands x < 1 always.
  auto timed = one_clock_game({{"A", ""}, {"B", ""}},
                              {{"A", "B", "x>=1", "", "x=0", "", true}, {"B", "A", "", "", "", "", true}},
                              {"control: A[] (P.x < 1 && A<> P.B)", "control: A[] (P.x <= 1 && A<> P.B)"});
  EXPECT_FALSE(buchi_won(*timed, 0));
  EXPECT_TRUE(buchi_won(*timed, 1));
}

// Ties go to the environment: at x == 1 the controller's move to B competes
// with the environment's move to Sink, which the environment takes.
TEST(BuchiQuery, TiesGoToTheEnvironment) {
  auto m = one_clock_game({{"A", "x<=1"}, {"B", ""}, {"Sink", ""}},
                          {{"A", "B", "x==1", "", "x=0", "", true},
                           {"B", "A", "", "", "", "", true},
                           {"A", "Sink", "x==1", "", "", "", false}},
                          {"control: A[] A<> P.B"});
  EXPECT_FALSE(buchi_won(*m, 0));
}

// The observer's names are refused if the model already uses them.
TEST(BuchiQuery, ObserverNameClashIsRefused) {
  Tmpl t{"gotiga_Divergence", "clock x;", {{"A", ""}}, {}, ""};
  auto m =
      load_text(make_xml("", {t}, "system gotiga_Divergence;"), {"control: A[] A<> gotiga_Divergence.A"});
  ASSERT_FALSE(m->diagnostics.has_errors()) << diagnostics_text(m->diagnostics);
  EXPECT_THROW(game::solve_buchi(m->system, m->queries.at(0)), models::InputError);
}
