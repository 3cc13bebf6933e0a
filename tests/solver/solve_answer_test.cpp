// report::answer_query, `gotiga solve`'s answer to one query, called as a
// library: verdicts, the strategy and the controller as requested, and limits
// that carry their kind (the flag that raises one is the CLI's to name).

#include "gotiga/report/solve_answer.hpp"

#include <gtest/gtest.h>

#include "solver_test_support.hpp"

// The models below are aggregates with most fields left empty on purpose.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace gotiga::testing {
namespace {

// P reaches B after one time unit if the controller takes a; the environment
// may first move to the trap C.
std::unique_ptr<LoadedModel> small_game() {
  Tmpl p{"P",
         "clock x;",
         {{"A", "x <= 2"}, {"B"}, {"C"}},
         {{"A", "B", "x >= 1"}, {"A", "C", "x < 1", "", "", "", false}}};
  return load_model("", {p}, "system P;", {"control: A<> P.B", "E<> P.C", "control: A[] not P.C"});
}

TEST(SolveAnswer, AnswersControlAndPlainQueries) {
  const auto m = small_game();
  report::AnswerRequest request;
  request.strategy_format = "text";
  const report::QueryAnswer lost = report::answer_query(m->system, m->queries[0], request);
  EXPECT_EQ(lost.status, "not_satisfied");  // the environment moves to C before x reaches 1
  EXPECT_FALSE(lost.strategy_text.empty());
  EXPECT_FALSE(lost.limit_kind);
  const report::QueryAnswer reached = report::answer_query(m->system, m->queries[1], request);
  EXPECT_EQ(reached.status, "satisfied");
  EXPECT_TRUE(reached.strategy_text.empty());  // a plain query has no strategy
  EXPECT_EQ(report::answer_query(m->system, m->queries[2], request).status, "not_satisfied");
}

TEST(SolveAnswer, ControllerOfAWonGameIsReverified) {
  Tmpl p{"P", "clock x;", {{"A", "x <= 2"}, {"B"}}, {{"A", "B", "x >= 1"}}};
  const auto m = load_model("", {p}, "system P;", {"control: A<> P.B"});
  report::AnswerRequest request;
  request.recheck = true;
  const report::QueryAnswer won = report::answer_query(m->system, m->queries[0], request);
  EXPECT_EQ(won.status, "satisfied");
  EXPECT_EQ(won.controller_status, "passed") << won.controller_message;
  EXPECT_FALSE(won.controller_json.empty());
}

TEST(SolveAnswer, LimitsCarryTheirKindAndNameNoFlag) {
  // The plain query is unreachable: its search must store every state.
  const auto m = load_model("",
                            {Tmpl{"P",
                                  "clock x;",
                                  {{"A", "x <= 2"}, {"B"}, {"C"}},
                                  {{"A", "B", "x >= 1"}, {"A", "C", "x < 1", "", "", "", false}}}},
                            "system P;", {"control: A<> P.B", "E<> P.B and P.C"});
  report::AnswerRequest request;
  request.options.solver.max_states = 1;
  for (std::size_t k : {0u, 1u}) {
    const report::QueryAnswer answer = report::answer_query(m->system, m->queries[k], request);
    EXPECT_EQ(answer.status, "limit") << k;
    ASSERT_TRUE(answer.limit_kind) << k;
    EXPECT_EQ(*answer.limit_kind, models::LimitKind::stored_states) << k;
    EXPECT_EQ(answer.message.find("--"), std::string::npos) << answer.message;
  }
}

}  // namespace
}  // namespace gotiga::testing
