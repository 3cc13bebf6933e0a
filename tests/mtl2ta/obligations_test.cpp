// Bounded-obligation observers on hand-made words: interval ends exactly
// reached, strict and non-strict ends, equal time stamps, the last position,
// slots freed by answers and by younger matured positions, and overflow.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gotiga::mtl2ta::testing {
namespace {

Observer with_slots(const std::string& text, int slots) {
  ObserverOptions options;
  options.obligations = slots;
  models::Diagnostics d;
  ObserverSet set = compile_observers({ground_constraint(text)}, d, options);
  d.throw_if_errors();
  return set.observers.at(0);
}

// Runs the observer of `text` with `slots` slots over (time, p, q) positions.
struct Played {
  Played(const std::string& text, int slots) : observer(with_slots(text, slots)), run(observer, 1) {}
  Played& at(Time t, bool p, bool q) {
    run.step(t, {{"p", p}, {"q", q}});
    return *this;
  }
  Observer observer;
  ObserverRunner run;
};

TEST(Obligations, ResponseWindowEndsAreInclusiveWhenClosed) {
  {  // answered exactly 2 after the request
    Played r("G (p -> F[2,5] q)", 1);
    r.at(0, false, false).at(1, true, false).at(3, false, true);
    EXPECT_FALSE(r.run.verdict_violation());
  }
  {  // 1.5 after is too early, 5 after is in time
    Played r("G (p -> F[2,5] q)", 1);
    r.at(0, false, false).at(1, true, false).at(Time(5, 2), false, true);
    EXPECT_TRUE(r.run.pending());
    r.at(6, false, true);
    EXPECT_FALSE(r.run.verdict_violation());
  }
  {  // 5.5 after is late: a violation, not an overflow
    Played r("G (p -> F[2,5] q)", 1);
    r.at(0, false, false).at(1, true, false).at(Time(13, 2), false, true);
    EXPECT_TRUE(r.run.violated());
    EXPECT_EQ(r.run.location(), "bad");
  }
}

TEST(Obligations, ResponseWindowEndsAreExclusiveWhenOpen) {
  Played r("G (p -> F(2,5) q)", 1);
  r.at(0, false, false).at(1, true, false).at(3, false, true);  // exactly 2 after: too early
  EXPECT_TRUE(r.run.pending());
  r.at(6, false, true);  // exactly 5 after: too late
  EXPECT_TRUE(r.run.violated());
  Played s("G (p -> F(2,5) q)", 1);
  s.at(0, false, false).at(1, true, false).at(Time(11, 2), false, true);
  EXPECT_FALSE(s.run.verdict_violation());
}

TEST(Obligations, RequestsAtOneTimeStampShareASlot) {
  Played r("G (p -> F[2,5] q)", 1);
  r.at(0, false, false).at(1, true, false).at(1, false, false).at(1, true, false);
  EXPECT_NE(r.run.location(), "overflow");
  r.at(3, false, true);  // answers all three
  EXPECT_FALSE(r.run.verdict_violation());
}

TEST(Obligations, ASecondRequestLaterNeedsASecondSlot) {
  Played one("G (p -> F[2,5] q)", 1);
  one.at(0, false, false).at(1, true, false).at(Time(3, 2), true, false);
  EXPECT_EQ(one.run.location(), "overflow");
  EXPECT_TRUE(one.run.violated());  // overflow counts as a violation
  one.at(4, false, true);
  EXPECT_EQ(one.run.location(), "overflow");  // a sink
  Played two("G (p -> F[2,5] q)", 2);
  two.at(0, false, false).at(1, true, false).at(Time(3, 2), true, false).at(Time(7, 2), false, true);
  EXPECT_FALSE(two.run.verdict_violation());  // 2.5 and 2 after: both answered
}

TEST(Obligations, AnAnswerFreesItsSlotForARequestAtTheSamePosition) {
  Played r("G (p -> F[2,5] q)", 1);
  r.at(0, false, false).at(1, true, false).at(3, true, true);
  EXPECT_NE(r.run.location(), "overflow");
  EXPECT_TRUE(r.run.pending());  // the new request, at the last position: a violation if the word ends
  EXPECT_TRUE(r.run.verdict_violation());
  r.at(5, false, true);
  EXPECT_FALSE(r.run.verdict_violation());
}

TEST(Obligations, UntilWindowFailsWhenTheHoldFailsBeforeTheAnswer) {
  // G (p -> (q U[1,2] !q)): q must hold strictly between the request and the answer.
  Played r("G (p -> (q U[1,2] !q))", 1);
  r.at(0, false, true).at(1, true, true).at(Time(3, 2), false, false);  // !q 0.5 after: too early, fails
  EXPECT_TRUE(r.run.violated());
}

TEST(Obligations, PastWindowEndsAndTheLastPosition) {
  for (auto [t, ok] :
       {std::pair{Time(2), true}, {Time(5), true}, {Time(3, 2), false}, {Time(11, 2), false}}) {
    Played r("G (p -> O[2,5] q)", 1);
    r.at(0, false, true).at(t, true, false);
    EXPECT_EQ(r.run.verdict_violation(), !ok) << "p at " << t.to_string();
  }
  for (auto [t, ok] : {std::pair{Time(2), false}, {Time(5), false}, {Time(3), true}}) {
    Played r("G (p -> O(2,5) q)", 1);
    r.at(0, false, true).at(t, true, false);
    EXPECT_EQ(r.run.verdict_violation(), !ok) << "p at " << t.to_string();
  }
}

TEST(Obligations, SinceWindowForgetsPositionsWhenTheHoldFails) {
  // p S[1,2] q at time 2 needs a q 1..2 earlier with p at every position in between.
  Played s("G (p -> (p S[1,2] q))", 1);
  s.at(0, false, true).at(1, true, false).at(Time(3, 2), true, false);
  EXPECT_FALSE(s.run.verdict_violation());  // at 1 and 3/2: q 1 and 3/2 earlier, p in between
  Played u("G (p -> (p S[1,2] q))", 1);
  u.at(0, false, true).at(Time(1, 2), false, false).at(1, true, false).at(Time(3, 2), true, false);
  EXPECT_TRUE(u.run.verdict_violation());  // the position at 1/2 without p breaks the q at 0
}

TEST(Obligations, AYoungerMaturedPositionFreesTheOlderOne) {
  // q every 1/2 with the window [1,2]: at most two positions in transit (clock
  // < 1) and the youngest matured one are needed, not the five inside 2.
  Played r("G (p -> O[1,2] q)", 3);
  for (int k = 0; k <= 12; ++k) r.at(Time(k, 2), k % 3 == 2, true);
  EXPECT_NE(r.run.location(), "overflow");
  EXPECT_FALSE(r.run.verdict_violation());
}

TEST(Obligations, OverflowIsItsOwnPredicateAndPartOfTheErrorPredicate) {
  models::Diagnostics d;
  ObserverSet set = compile_observers(
      {ground_constraint("G (p -> F[1,2] q)", {}, "a"), ground_constraint("G (p -> F[0,2] q)", {}, "b")}, d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_EQ(set.overflow_predicate(), "obs_a_overflow");
  EXPECT_EQ(set.error_predicate(), "obs_a_violated || obs_b_violated");
  EXPECT_TRUE(set.observers[1].overflow_variable.empty());
}

}  // namespace
}  // namespace gotiga::mtl2ta::testing
