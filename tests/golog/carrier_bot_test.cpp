// The seed's carrier bot: the PTA has 5 locations and 4 edges, one final,
// and every edge's updates are exactly what the paper's successor state
// axioms (Equations 5-8) say, also after an XML export and re-import.

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>

#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "support.hpp"

namespace gotiga::golog {
namespace {

using State = std::map<std::string, bool>;  // UPPAAL atom text -> value

const std::vector<std::string> locations = {"m1", "m2"};

// Equation 9 (Spacious is rigid, a constant).
State initial_state() {
  State s;
  for (const auto& l : locations) {
    s["RAt[" + l + "]"] = l == "m1";
    s["At[o1][" + l + "]"] = l == "m2";
    for (const auto& g : locations) s["Perf_goto[" + l + "][" + g + "]"] = false;
  }
  s["Holding[o1]"] = false;
  s["Perf_pick[o1]"] = false;
  return s;
}

// Equations 5-8 for action `a` (written as in the paper: s_goto(m1,m2), e_pick(o1), ...).
State successor(const State& s, const std::string& a) {
  State n;
  std::smatch m;
  for (const auto& l : locations) {
    // (5) [a]RAt(l) == exists s. a = e_goto(s,l)  |  RAt(l) & !exists s',g'. a = s_goto(s',g')
    bool ends_at_l = false;
    for (const auto& from : locations) ends_at_l = ends_at_l || a == "e_goto(" + from + "," + l + ")";
    n["RAt[" + l + "]"] = ends_at_l || (s.at("RAt[" + l + "]") && a.rfind("s_goto(", 0) != 0);
    // (6) [a]At(p,l) == At(p,l) & a != s_pick(p)
    n["At[o1][" + l + "]"] = s.at("At[o1][" + l + "]") && a != "s_pick(o1)";
    // (8) [a]Perf(a') == a = s_a' | Perf(a') & a != e_a'
    for (const auto& g : locations) {
      std::string args = "(" + l + "," + g + ")";
      std::string key = "Perf_goto[" + l + "][" + g + "]";
      n[key] = a == "s_goto" + args || (s.at(key) && a != "e_goto" + args);
    }
  }
  // (7) [a]Holding(p) == a = e_pick(p) | Holding(p)
  n["Holding[o1]"] = a == "e_pick(o1)" || s.at("Holding[o1]");
  n["Perf_pick[o1]"] = a == "s_pick(o1)" || (s.at("Perf_pick[o1]") && a != "e_pick(o1)");
  return n;
}

// "X = true, Y = false, program_action = ACT_.., ..." -> assignments.
std::map<std::string, std::string> assignments(const std::string& text) {
  std::map<std::string, std::string> out;
  std::regex item(R"(\s*([^=,]+?)\s*=\s*([^,]+?)\s*(,|$))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator(); ++it)
    out[(*it)[1]] = (*it)[2];
  return out;
}

// Walks the (linear) PTA from the initial location and checks every edge against the axioms.
void check_against_successor_state_axioms(const models::Network& net) {
  const models::Template* t = net.find_template("Program");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->locations.size(), 5U);
  ASSERT_EQ(t->edges.size(), 4U);
  std::map<std::string, const models::Edge*> out_edge;
  for (const auto& e : t->edges) {
    ASSERT_EQ(out_edge.count(e.source), 0U) << "the carrier bot's PTA is a chain";
    out_edge[e.source] = &e;
  }
  std::vector<std::string> actions;
  State state = initial_state();
  std::string at = t->initial;
  std::set<std::string> visited{at};
  while (out_edge.count(at)) {
    const models::Edge& e = *out_edge[at];
    std::string action = e.comments.text;
    actions.push_back(action);
    auto updates = assignments(e.assignment.text);
    // The action is visible: program_action names it.
    std::string constant = "ACT_" + std::regex_replace(action, std::regex(R"([(),]+)"), "_");
    while (!constant.empty() && constant.back() == '_') constant.pop_back();
    EXPECT_EQ(updates["program_action"], constant);
    EXPECT_EQ(e.controllable, action.rfind("s_", 0) == 0) << action;
    State expected = successor(state, action);
    State actual = state;
    // Both actions are timed (program.golog): a start resets the clock, an end is bounded by it.
    if (action.rfind("s_", 0) == 0) {
      EXPECT_EQ(updates["c0"], "0") << action;
    } else {
      EXPECT_NE(e.guard.text.find("c0 <= "), std::string::npos) << action;
    }
    for (const auto& [lhs, rhs] : updates) {
      if (lhs == "program_action" || lhs == "program_final" || lhs == "c0") continue;
      ASSERT_TRUE(actual.count(lhs)) << "unexpected update of " << lhs;
      ASSERT_TRUE(rhs == "true" || rhs == "false");
      EXPECT_NE(actual[lhs], rhs == "true") << action << " assigns an unchanged atom " << lhs;
      actual[lhs] = rhs == "true";
    }
    EXPECT_EQ(actual, expected) << "after " << action;
    state = expected;
    at = e.target;
    EXPECT_TRUE(visited.insert(at).second);
    EXPECT_EQ(updates["program_final"], out_edge.count(at) ? "false" : "true");
  }
  EXPECT_EQ(actions,
            (std::vector<std::string>{"s_goto(m1,m2)", "e_goto(m1,m2)", "s_pick(o1)", "e_pick(o1)"}));
  EXPECT_EQ(visited.size(), 5U);
  EXPECT_TRUE(state.at("Holding[o1]"));
  EXPECT_TRUE(state.at("RAt[m2]"));
}

PtaResult carrier_bot() {
  models::Diagnostics d;
  CheckedProgram p = load_program_file(testing::example_path("carrier-bot"), d);
  return translate(p, {}, d);
}

TEST(CarrierBot, UnfoldsToFiveLocationsAndFourEdges) {
  PtaResult r = carrier_bot();
  EXPECT_EQ(r.unfolding.report.locations, 5U);
  EXPECT_EQ(r.unfolding.report.edges, 4U);
  EXPECT_EQ(r.unfolding.report.final_locations, 1U);
  EXPECT_EQ(r.unfolding.report.dead_ends, 0U);
  EXPECT_EQ(r.unfolding.report.clocks, 1U);  // goto and pick never run at once: one clock
  EXPECT_EQ(r.unfolding.report.atoms, 10U);  // RAt x2, At x2, Holding x1, Perf x5 (reference note 4.1)
  EXPECT_TRUE(r.unfolding.configurations[4].final);
  EXPECT_EQ(r.network.templates[0].locations[4].comment, "{RAt(m2), Holding(o1)} nil (final)");
}

TEST(CarrierBot, EdgesFollowTheSuccessorStateAxioms) {
  check_against_successor_state_axioms(carrier_bot().network);
}

TEST(CarrierBot, DeclarationsFollowTheNamingContract) {
  const std::string& decl = carrier_bot().network.declarations.text;
  for (const char* line :
       {"typedef int[0,1] Location;", "const int m1 = 0;", "const int m2 = 1;", "const int o1 = 0;",
        "bool RAt[2] = {true, false};", "bool At[1][2] = {{false, true}};",
        "const bool Spacious[2] = {true, false};", "bool Perf_goto[2][2]", "bool Perf_pick[1]",
        "const int ACT_NONE = 0;", "const int ACT_s_pick_o1 = ", "int[0,10] program_action = ACT_NONE;",
        "bool program_final = false;"})
    EXPECT_NE(decl.find(line), std::string::npos) << line;
}

TEST(CarrierBot, ExportedXmlReimportsWithTheSameAutomaton) {
  PtaResult r = carrier_bot();
  models::Diagnostics d;
  std::string xml = exporters::to_uppaal_xml(r.network, {}, d);
  models::Network back = importers::read_uppaal_xml(xml, "carrier.xml", d);
  ASSERT_FALSE(d.has_errors()) << d.all().front().format();
  EXPECT_EQ(back.declarations.text, r.network.declarations.text);
  const models::Template* a = r.network.find_template("Program");
  const models::Template* b = back.find_template("Program");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->locations.size(), a->locations.size());
  ASSERT_EQ(b->edges.size(), a->edges.size());
  EXPECT_EQ(b->find_location_by_id(b->initial)->internal_name, "L0");
  for (std::size_t i = 0; i < a->edges.size(); ++i) {
    const auto& x = a->edges[i];
    const auto& y = b->edges[i];
    EXPECT_EQ(b->find_location_by_id(y.source)->internal_name,
              a->find_location_by_id(x.source)->internal_name);
    EXPECT_EQ(b->find_location_by_id(y.target)->internal_name,
              a->find_location_by_id(x.target)->internal_name);
    EXPECT_EQ(y.assignment.text, x.assignment.text);
    EXPECT_EQ(y.guard.text, x.guard.text);
    EXPECT_EQ(y.controllable, x.controllable);
    EXPECT_EQ(y.comments.text, x.comments.text);
  }
  check_against_successor_state_axioms(back);
}

}  // namespace
}  // namespace gotiga::golog
