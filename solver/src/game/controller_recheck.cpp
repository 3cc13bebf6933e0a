// Re-verification of a closed loop with the project's model checker.

#include <chrono>
#include <map>
#include <optional>
#include <unordered_map>

#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/solver/game/controller.hpp"

namespace gotiga::solver::game {

namespace {

namespace lang = models::language;

std::string first_error(const models::Diagnostics& diagnostics) {
  for (const auto& d : diagnostics.all())
    if (d.severity == models::Severity::error) return d.format();
  return "unknown error";
}

// A query as a reason names it briefly (obligation queries can be long).
std::string brief(const std::string& formula) {
  return formula.size() <= 160 ? formula : formula.substr(0, 150) + " ...";
}

std::string trace_text(const Trace& trace) {
  std::string out = trace.kind + ":\n";
  for (std::size_t k = 0; k < trace.symbolic.size(); ++k) {
    const auto& step = trace.symbolic[k];
    if (trace.loop_start >= 0 && static_cast<std::size_t>(trace.loop_start) == k)
      out += "  -- loop starts here --\n";
    if (!step.transition.empty()) out += "  --> " + step.transition + "\n";
    out += "  " + step.state + (step.zone.empty() ? std::string() : "  [" + step.zone + "]") + "\n";
  }
  if (!trace.ending.empty()) out += "  (" + trace.ending + ")\n";
  return out;
}

struct SearchOutcome {
  bool violated = false;
  std::string trace;
  std::size_t states = 0;
  bool limit = false;
};

// The states reached before the goal (points satisfying it are not followed),
// searched breadth-first with inclusion, for a point that violates the stay
// condition or where the controller, in Decide/Advance, is deadlocked (it
// found no rule). Conservative: delay-closed zones are cut by the goal after
// the delay, so a few points reached only through the goal may be looked at.
// An obligation's federation over the plant's clocks, in the closed loop's clocks.
zones::Federation in_closed_loop(const zones::Federation& f, const std::vector<std::int32_t>& map,
                                 std::uint32_t dimension) {
  zones::Federation out(dimension);
  for (const zones::DBM& z : f) {
    std::vector<zones::ClockConstraint> constraints;
    for (const auto& c : z.minimal_constraints())
      constraints.push_back(
          {static_cast<std::uint32_t>(map[c.i]), static_cast<std::uint32_t>(map[c.j]), c.bound});
    out.add(zones::DBM::from_constraints(dimension, constraints));
  }
  return out;
}

SearchOutcome search_before_goal(const lang::CheckedSystem& system, const lang::Constraint* stay,
                                 const lang::Constraint* goal, std::int32_t controller, bool stay_violation,
                                 bool domain_violation, const ClosedLoop* obligations,
                                 std::size_t max_states) {
  SearchOutcome out;
  ZoneGraphOptions graph_options;
  graph_options.extrapolation = Extrapolation::max_bounds;
  if (stay) graph_options.extra_constraints.push_back(stay);
  if (goal) graph_options.extra_constraints.push_back(goal);
  ZoneGraph graph(system, graph_options);
  const std::int32_t decide = system.find_location(controller, "Decide");
  const std::int32_t advance = system.find_location(controller, "Advance");
  // Obligations per controller location, in the closed loop's clocks.
  std::map<std::int32_t, std::vector<std::pair<zones::Federation, zones::Federation>>> owed;
  std::int32_t moved_slot = -1;
  if (obligations) {
    std::vector<std::int32_t> map(obligations->clock_names.size(), 0);
    for (std::size_t i = 1; i < map.size(); ++i) {
      map[i] = -1;
      for (std::int32_t c = 1; c < system.clock_count(); ++c)
        if (system.clocks[static_cast<std::size_t>(c)].name == obligations->clock_names[i]) map[i] = c;
      if (map[i] < 0)
        throw ModelError({}, "clock " + obligations->clock_names[i] + " is not in the closed loop");
    }
    for (const auto& o : obligations->obligations)
      owed[system.find_location(controller, o.location)].emplace_back(
          in_closed_loop(o.points, map, graph.dimension()), in_closed_loop(o.moves, map, graph.dimension()));
    for (std::size_t v = 0; v < system.variables.size(); ++v)
      if (system.variables[v].name == "gotiga_moved") moved_slot = static_cast<std::int32_t>(v);
  }
  struct Node {
    DiscreteId discrete;
    zones::DBM zone;
    std::int64_t parent;
    std::string via;
  };
  std::vector<Node> nodes;
  std::unordered_map<DiscreteId, std::vector<std::size_t>> passed;
  auto admit = [&](DiscreteId d, zones::DBM zone, std::int64_t parent, std::string via) {
    auto& list = passed[d];
    for (auto k : list)
      if (zone.is_subset_of(nodes[k].zone)) return;
    list.push_back(nodes.size());
    nodes.push_back({d, std::move(zone), parent, std::move(via)});
  };
  SymbolicState init = graph.initial();
  if (init.zone.is_empty()) return out;
  admit(init.discrete, std::move(init.zone), -1, "");
  std::vector<Successor> successors;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (max_states && nodes.size() > max_states) {
      out.limit = true;
      break;
    }
    const DiscreteId d = nodes[k].discrete;
    zones::Federation before(nodes[k].zone);
    if (goal) before.subtract(graph.evaluate(*goal, d));
    if (before.is_empty()) continue;
    bool bad = false;
    if (stay_violation && stay) {
      zones::Federation violating = before;
      violating.intersect(graph.evaluate(*stay, d, true));
      bad = !violating.is_empty();
    }
    if (!bad && domain_violation) {
      const auto location = graph.store().locations(d)[static_cast<std::size_t>(controller)];
      if (location == decide || location == advance) {
        zones::Federation stuck = graph.deadlocked(d, nodes[k].zone);
        stuck.intersect(before);
        bad = !stuck.is_empty();
      }
    }
    if (!bad && !owed.empty()) {
      const auto location = graph.store().locations(d)[static_cast<std::size_t>(controller)];
      auto it = owed.find(location);
      const bool moved =
          moved_slot >= 0 && graph.store().variables(d)[static_cast<std::size_t>(moved_slot)] != 0;
      if (it != owed.end() && !moved)
        for (const auto& [points, moves] : it->second) {
          zones::Federation missing = before;
          missing.intersect(points);
          if (missing.is_empty()) continue;
          missing.subtract(moves);
          if (!missing.is_empty()) {
            bad = true;
            break;
          }
        }
    }
    if (bad) {
      out.violated = true;
      std::vector<std::size_t> path;
      for (std::int64_t at = static_cast<std::int64_t>(k); at >= 0;
           at = nodes[static_cast<std::size_t>(at)].parent)
        path.push_back(static_cast<std::size_t>(at));
      out.trace = "path to the violation:\n";
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        const Node& n = nodes[*it];
        if (!n.via.empty()) out.trace += "  --> " + n.via + "\n";
        out.trace += "  " + graph.describe_discrete(n.discrete) + "  [" + graph.describe_zone(n.zone) + "]\n";
      }
      break;
    }
    for (const zones::DBM& part : before) {
      successors.clear();
      graph.successors(d, part, successors);
      for (auto& s : successors) {
        const Transition& t = graph.transitions(d)[s.transition];
        admit(t.target, std::move(s.zone), static_cast<std::int64_t>(k), graph.describe_transition(t));
      }
    }
  }
  out.states = nodes.size();
  return out;
}

}  // namespace

RecheckResult recheck(const ClosedLoop& loop, const RecheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RecheckResult result;
  auto finish = [&]() {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  models::Diagnostics diagnostics;
  lang::CheckedSystem system = lang::check_network(loop.network, diagnostics);
  if (diagnostics.has_errors()) {
    result.reason = "the closed loop does not type-check: " + first_error(diagnostics);
    return finish();
  }
  std::vector<models::Query> queries;
  std::vector<std::size_t> compiled_index(loop.queries.size(), 0);
  for (std::size_t k = 0; k < loop.queries.size(); ++k) {
    if (loop.queries[k].method != RecheckQuery::Method::model_checker) continue;
    compiled_index[k] = queries.size();
    models::Query query;
    query.formula.text = loop.queries[k].formula;
    queries.push_back(std::move(query));
  }
  std::vector<lang::CheckedQuery> checked = lang::check_queries(system, queries, diagnostics);
  if (diagnostics.has_errors() || checked.size() != queries.size()) {
    result.reason = "a recheck query does not compile: " + first_error(diagnostics);
    return finish();
  }
  std::int32_t controller = -1;
  for (std::size_t p = 0; p < system.processes.size(); ++p)
    if (system.processes[p].name == loop.controller) controller = static_cast<std::int32_t>(p);
  if (controller < 0) {
    result.reason = "the closed loop has no process " + loop.controller;
    return finish();
  }
  auto predicate = [&](const std::string& text) -> std::optional<lang::Constraint> {
    if (text.empty()) return std::nullopt;
    models::Text t;
    t.text = text;
    return lang::compile_predicate(system, t, diagnostics);
  };
  const auto stay = predicate(loop.stay);
  const auto goal = predicate(loop.goal);
  if (diagnostics.has_errors()) {
    result.reason = "the objective does not compile on the closed loop: " + first_error(diagnostics);
    return finish();
  }
  result.status = RecheckResult::Status::passed;
  for (std::size_t k = 0; k < loop.queries.size(); ++k) {
    if (loop.queries[k].method == RecheckQuery::Method::before_goal) {
      RecheckResult::Check check;
      check.query = loop.queries[k];
      const auto t0 = std::chrono::steady_clock::now();
      SearchOutcome o;
      try {
        o = search_before_goal(system, stay ? &*stay : nullptr, goal ? &*goal : nullptr, controller,
                               check.query.stay_violation, check.query.domain_violation,
                               check.query.obligations ? &loop : nullptr, options.max_states);
      } catch (const ModelError& e) {
        result.status = RecheckResult::Status::failed;
        result.reason = "'" + brief(check.query.formula) + "' could not be checked: " + e.what();
        result.checks.push_back(check);
        break;
      }
      check.states = o.states;
      check.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      check.verdict = o.limit ? "limit" : o.violated ? "not satisfied" : "satisfied";
      result.checks.push_back(check);
      if (o.limit) {
        result.status = RecheckResult::Status::limit_reached;
        result.reason = "'" + brief(check.query.formula) + "' undecided: more than " +
                        std::to_string(options.max_states) + " states";
        break;
      }
      if (o.violated) {
        result.status = RecheckResult::Status::failed;
        result.reason = "before the goal, " + check.query.meaning + " fails";
        result.trace = o.trace;
        break;
      }
      continue;
    }
    CheckOptions check_options;
    check_options.max_states = options.max_states;
    check_options.want_trace = true;
    RecheckResult::Check check;
    check.query = loop.queries[k];
    CheckResult r;
    try {
      r = check_query(system, checked[compiled_index[k]], check_options);
    } catch (const ModelError& e) {
      result.status = RecheckResult::Status::failed;
      result.reason = "'" + brief(check.query.formula) + "' could not be checked: " + e.what();
      result.checks.push_back(check);
      break;
    }
    check.states = r.statistics.stored;
    check.seconds = r.statistics.seconds;
    if (r.verdict == Verdict::satisfied) {
      check.verdict = "satisfied";
      result.checks.push_back(check);
      continue;
    }
    if (r.verdict == Verdict::limit_reached) {
      check.verdict = "limit";
      result.status = RecheckResult::Status::limit_reached;
      result.reason = "'" + brief(check.query.formula) + "' undecided: " + r.message;
    } else {
      check.verdict = "not satisfied";
      result.status = RecheckResult::Status::failed;
      result.reason =
          "'" + brief(check.query.formula) + "' is not satisfied (" + check.query.meaning + " fails)";
      if (r.trace) result.trace = trace_text(*r.trace);
    }
    result.checks.push_back(check);
    break;
  }
  return finish();
}

}  // namespace gotiga::solver::game
