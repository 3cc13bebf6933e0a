// Labels repeated within a template (generated controllers repeat the same
// guards and updates on many edges) and templates instantiated many times:
// the checker parses a repeated text once, yet every label keeps its own
// positions (diagnostics, run-time error sites), a text whose first parse
// failed is reported at every label, and every instance folds its own
// arguments.

#include <gtest/gtest.h>

#include "language_test_support.hpp"

using namespace gotiga::models;
using namespace gotiga::models::language;
using namespace gotiga::models::test;

namespace {

// Template P with edges A -> B, one per guard/update pair; edge k's labels
// start at line 10 * (k + 1), column k + 3 of the file.
Network repeated_edges(const std::string& globals,
                       const std::vector<std::pair<std::string, std::string>>& labels,
                       const std::string& parameters = "", const std::string& system = "system P;") {
  std::vector<EdgeSpec> edges;
  for (const auto& [guard, update] : labels) edges.push_back(EdgeSpec{"A", "B", "", guard, "", update});
  Network n =
      make_network(globals, {TemplateSpec{"P", parameters, "", {{"A", ""}, {"B", ""}}, edges}}, system);
  for (std::size_t k = 0; k < n.templates[0].edges.size(); ++k) {
    Edge& e = n.templates[0].edges[k];
    for (Text* t : {&e.guard, &e.assignment}) {
      t->origin.line = 10 * static_cast<int>(k + 1);
      t->origin.column = static_cast<int>(k) + 3;
    }
  }
  return n;
}

std::vector<std::string> errors(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Diagnostic& x : d.all())
    if (x.severity == Severity::error)
      out.push_back(x.where.to_string() + " " + x.where.element.str() + " " + x.message);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(RepeatedLabels, TypeErrorsInRepeatedGuardsKeepTheirOwnPositions) {
  Diagnostics d;
  // The error is on the label's first line (shifted by the label's column) and,
  // in the second text, on its second line (column as written).
  Network n = repeated_edges(
      "chan c; int v;",
      {{"v > 0 && c > 1", ""}, {"v > 0 && c > 1", ""}, {"v > 0 &&\n  c > 1", ""}, {"v > 0 &&\n  c > 1", ""}});
  check_network(n, d);
  std::vector<std::string> e = errors(d);
  ASSERT_EQ(e.size(), 4u) << joined(e);
  EXPECT_EQ(e[0].rfind("test.xml:10:12 /nta/template[1]/transition[1]/label[guard] ", 0), 0u) << e[0];
  EXPECT_EQ(e[1].rfind("test.xml:20:13 /nta/template[1]/transition[2]/label[guard] ", 0), 0u) << e[1];
  EXPECT_EQ(e[2].rfind("test.xml:31:3 /nta/template[1]/transition[3]/label[guard] ", 0), 0u) << e[2];
  EXPECT_EQ(e[3].rfind("test.xml:41:3 /nta/template[1]/transition[4]/label[guard] ", 0), 0u) << e[3];
}

TEST(RepeatedLabels, ParseErrorsInRepeatedLabelsAreReportedAtEveryLabel) {
  Diagnostics d;
  Network n = repeated_edges("int v;", {{"v >", ""}, {"v >", ""}, {"", "v = "}, {"", "v = "}});
  check_network(n, d);
  std::vector<std::string> e = errors(d);
  ASSERT_EQ(e.size(), 4u) << joined(e);
  EXPECT_NE(e[0].find("transition[1]/label[guard]"), std::string::npos) << e[0];
  EXPECT_NE(e[1].find("transition[2]/label[guard]"), std::string::npos) << e[1];
  EXPECT_NE(e[2].find("transition[3]/label[assignment]"), std::string::npos) << e[2];
  EXPECT_NE(e[3].find("transition[4]/label[assignment]"), std::string::npos) << e[3];
  EXPECT_EQ(e[0].rfind("test.xml:10:", 0), 0u) << e[0];
  EXPECT_EQ(e[1].rfind("test.xml:20:", 0), 0u) << e[1];
}

TEST(RepeatedLabels, RunTimeErrorSitesOfRepeatedUpdatesAreTheirOwn) {
  Diagnostics d;
  Network n = repeated_edges("int i; int a[2];", {{"", "a[i] = 1"}, {"", "a[i] = 1"}});
  CheckedSystem s = check_network(n, d);
  ASSERT_TRUE(d.empty()) << joined(errors(d));
  bool first = false, second = false;
  for (const ErrorSite& site : s.program.sites) {
    if (site.where.element.str() == "/nta/template[1]/transition[1]/label[assignment]") {
      EXPECT_EQ(site.where.line, 10);
      EXPECT_GE(site.where.column, 3);
      first = true;
    }
    if (site.where.element.str() == "/nta/template[1]/transition[2]/label[assignment]") {
      EXPECT_EQ(site.where.line, 20);
      EXPECT_GE(site.where.column, 4);
      second = true;
    }
  }
  EXPECT_TRUE(first);
  EXPECT_TRUE(second);
}

// The same guard text on two edges of a template instantiated three times:
// each instance folds `id == 1` with its own argument, on both edges.
TEST(RepeatedLabels, EveryInstanceFoldsItsOwnArguments) {
  Diagnostics d;
  Network n = repeated_edges("int v[3];", {{"id == 1", "v[id] = id + 1"}, {"id == 1", "v[id] = id + 1"}},
                             "const int[0,2] id", "system P;");
  CheckedSystem s = check_network(n, d);
  ASSERT_TRUE(d.empty()) << joined(errors(d));
  ASSERT_EQ(s.processes.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    ASSERT_EQ(s.processes[p].edges.size(), 2u);
    for (const CheckedEdge& e : s.processes[p].edges) {
      // A guard that folds to true is no constraint (root -1).
      if (p == 1) {
        EXPECT_EQ(e.guard.root, -1) << "process " << p;
      } else {
        ASSERT_GE(e.guard.root, 0) << "process " << p;
        EXPECT_EQ(e.guard.nodes.at(static_cast<std::size_t>(e.guard.root)).kind,
                  ConstraintNode::Kind::constant_false)
            << "process " << p;
      }
    }
  }
  // Every instance's update writes its own slot with its own value.
  std::vector<std::int32_t> state = s.initial_state();
  Evaluator ev(s.program);
  for (std::size_t p = 0; p < 3; ++p) {
    EvaluationContext c;
    c.state = state.data();
    std::vector<ClockReset> resets;
    ev.apply(s.processes[p].edges[1].update, state, c, resets);
  }
  EXPECT_EQ(state, (std::vector<std::int32_t>{1, 2, 3}));
}

// A type error in a template instantiated three times is one diagnostic, at
// the template's label (not one per instance).
TEST(RepeatedLabels, TypeErrorInATemplateIsReportedOnceForAllInstances) {
  Diagnostics d;
  Network n = repeated_edges("chan c;", {{"c > id", ""}}, "const int[0,2] id", "system P;");
  CheckedSystem s = check_network(n, d);
  EXPECT_EQ(s.processes.size(), 3u);
  std::vector<std::string> e = errors(d);
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_EQ(e[0].rfind("test.xml:10:3 /nta/template[1]/transition[1]/label[guard] ", 0), 0u) << e[0];
}

}  // namespace
