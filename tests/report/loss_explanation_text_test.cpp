// report::loss_text and loss_json_members (report/loss_explanation.hpp): the
// counter-play's lines (the position that breaks marked, moves and fluent
// changes under their position, exact rational times) and the note printed
// instead of an unconfirmed counter-play.

#include <gtest/gtest.h>

#include "gotiga/report/loss_explanation.hpp"

namespace gotiga::report {
namespace {

namespace game = solver::game;

synthesis::LossExplanation example() {
  synthesis::LossExplanation loss;
  loss.plays = 8;
  synthesis::CounterPlayExplanation e;
  e.violates = "deadline";
  e.where = "c.mtl:3:1";
  e.at = 1;
  e.seed = 5;
  e.program_checked = true;
  e.ending = "objective violated at t=7/2";
  synthesis::CounterPlayPosition p0;
  p0.true_atoms = {"RAt(m1)"};
  synthesis::CounterPlayPosition p1;
  p1.time = game::Rational::of(7, 2);
  p1.action = "s_goto(m1,m2)";
  p1.moves = {{true, "Program", "L0", "L1", "s_goto(m1,m2)"}, {false, "Arm", "idle", "busy", ""}};
  p1.fluent_changes = {"RAt(m1): true -> false"};
  e.word = {p0, p1};
  loss.counter_play = e;
  return loss;
}

TEST(LossText, PrintsTheWordWithItsMovesAndMarksThePosition) {
  EXPECT_EQ(loss_text(example()),
            "counter-play constraint deadline (c.mtl:3:1) fails at position 1 (t=7/2); one play of the "
            "environment's counter-strategy (seed 5 of 8), confirmed by the MTL reference evaluator and the "
            "Golog interpreter:\n"
            "  0. t=0 {RAt(m1)}\n"
            "  1. t=7/2 s_goto(m1,m2) {}   <- deadline fails here\n"
            "       controller: Program L0 -> L1 (s_goto(m1,m2))\n"
            "       environment: Arm idle -> busy\n"
            "       fluents: RAt(m1): true -> false\n"
            "  end: objective violated at t=7/2\n");
}

TEST(LossText, JsonMembers) {
  const std::string j = loss_json_members(example());
  EXPECT_EQ(
      j.rfind("\"counter_play\": {\"violates\": \"deadline\", \"where\": \"c.mtl:3:1\", \"position\": 1, "
              "\"time\": \"7/2\", \"seed\": 5, \"plays\": 8,",
              0),
      0u)
      << j;
  EXPECT_NE(j.find("{\"by\": \"environment\", \"process\": \"Arm\", \"from\": \"idle\", \"to\": \"busy\"}"),
            std::string::npos)
      << j;
  EXPECT_EQ(j.find("never_finishes"), std::string::npos) << j;
}

TEST(LossText, AnUnconfirmedCounterPlayIsNotPrinted) {
  synthesis::LossExplanation loss;
  loss.unconfirmed = "none of 8 counter-plays was confirmed";
  EXPECT_EQ(loss_text(loss), "counter-play none printed: none of 8 counter-plays was confirmed\n");
  EXPECT_EQ(loss_json_members(loss),
            "\"counter_play\": null,\n  \"counter_play_note\": \"none of 8 counter-plays was confirmed\"");
  loss.never_finishes = synthesis::NeverFinishes{"e_goto(m1,m2)", "p.golog:20:5", "L1", "L2", "why"};
  EXPECT_EQ(
      loss_text(loss).rfind("never       the program can never finish: step e_goto(m1,m2) at p.golog:20:5 "
                            "(Program L1 -> L2) is never taken",
                            0),
      0u);
}

}  // namespace
}  // namespace gotiga::report
