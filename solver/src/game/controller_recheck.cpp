// Re-verification of a closed loop with the project's model checker.

#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <unordered_map>

#include "checked_closed_loop.hpp"
#include "gotiga/models/language/checked_system.hpp"
#include "gotiga/solver/checker/model_checker.hpp"
#include "gotiga/solver/game/controller.hpp"
#include "semantics/subsumption_store.hpp"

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

std::string trace_text(const lang::CheckedSystem& system, const Trace& trace) {
  std::string out = std::string(trace_kind_name(trace.kind)) + ":\n";
  for (std::size_t k = 0; k < trace.symbolic.size(); ++k) {
    const auto& step = trace.symbolic[k];
    if (trace.loop_start >= 0 && static_cast<std::size_t>(trace.loop_start) == k)
      out += "  -- loop starts here --\n";
    for (std::size_t e = 0; e < step.transition.size(); ++e) {
      const EdgeInstance& edge = step.transition[e];
      out += (e ? ", " : "  --> ") + system.describe_edge(edge.process, edge.edge, edge.bindings);
    }
    if (!step.transition.empty()) out += "\n";
    out += "  " + system.describe_discrete(step.state.locations, step.state.variables) + "  [" +
           zones::to_constraint_string(step.zone, trace.clock_names) + "]\n";
  }
  if (trace.ending != PathEnding::none) out += std::string("  (") + path_ending_text(trace.ending) + ")\n";
  return out;
}

// What the search of the states before the goal looks for: a point that
// violates the stay condition, a Decide/Advance deadlock (the controller found
// no rule), or a controller obligation that fails.
struct SearchGoals {
  bool stay_violation = false;
  bool domain_violation = false;
  const ClosedLoop* obligations = nullptr;
};

struct SearchOutcome {
  enum class Found {
    nothing,
    stay_violation,
    domain_violation,
    obligation,
    strict_bound
  } found = Found::nothing;
  std::string bound;  // strict_bound: the bound and where
  std::string trace;
  std::size_t explored = 0, stored = 0;
  bool limit = false;
};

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

// The states reached before the goal (points satisfying it are not followed),
// searched breadth-first with inclusion (a zone included in a stored one is
// dropped, a stored zone included in a new one is replaced), for what
// `goals` asks. Conservative: delay-closed zones are cut by the goal after
// the delay, so a few points reached only through the goal may be looked at.
SearchOutcome search_before_goal(const lang::CheckedSystem& system, const lang::Constraint* stay,
                                 const lang::Constraint* goal, std::int32_t controller,
                                 const SearchGoals& goals, std::size_t max_states) {
  SearchOutcome out;
  ZoneGraphOptions graph_options;
  graph_options.extrapolation = Extrapolation::max_bounds;  // sound for deadlock
  if (stay) graph_options.extra_constraints.push_back(stay);
  if (goal) graph_options.extra_constraints.push_back(goal);
  ZoneGraph graph(system, graph_options);
  const std::int32_t decide = system.find_location(controller, "Decide");
  const std::int32_t advance = system.find_location(controller, "Advance");
  // Obligations per controller location, in the closed loop's clocks.
  struct Owed {
    zones::Federation points, moves;
    const ControllerObligation* obligation;
  };
  std::map<std::int32_t, std::vector<Owed>> owed;
  std::int32_t moved_slot = -1;
  if (const ClosedLoop* loop = goals.obligations) {
    std::vector<std::int32_t> map(loop->clock_names.size(), 0);
    for (std::size_t i = 1; i < map.size(); ++i) {
      map[i] = -1;
      for (std::int32_t c = 1; c < system.clock_count(); ++c)
        if (system.clocks[static_cast<std::size_t>(c)].name == loop->clock_names[i]) map[i] = c;
      if (map[i] < 0) throw ModelError({}, "clock " + loop->clock_names[i] + " is not in the closed loop");
    }
    for (const auto& o : loop->obligations)
      owed[system.find_location(controller, o.location)].push_back(
          {in_closed_loop(o.points, map, graph.dimension()), in_closed_loop(o.moves, map, graph.dimension()),
           &o});
    for (std::size_t v = 0; v < system.variables.size(); ++v)
      if (system.variables[v].name == "gotiga_moved") moved_slot = static_cast<std::int32_t>(v);
  }
  constexpr std::uint32_t none = UINT32_MAX;
  struct Node {
    DiscreteId discrete;
    zones::DBM zone;
    std::uint32_t parent;
    std::uint32_t transition;        // in transitions(parent's state)
    std::uint32_t next_live = none;  // the store's link
    bool covered = false;
  };
  std::deque<Node> nodes;
  struct LiveNodes {
    std::deque<Node>* nodes;
    const zones::DBM& zone(std::uint32_t k) const { return (*nodes)[k].zone; }
    std::uint32_t& next(std::uint32_t k) { return (*nodes)[k].next_live; }
  };
  SubsumptionStore<LiveNodes> live(LiveNodes{&nodes}, true);  // per state: stored, not covered
  auto admit = [&](DiscreteId d, zones::DBM zone, std::uint32_t parent, std::uint32_t transition) {
    const auto index = static_cast<std::uint32_t>(nodes.size());
    if (live.insert(d, zone, index) != live.none) return;
    for (const std::uint32_t k : live.covered()) nodes[k].covered = true;  // its zone stays: a trace may pass
    nodes.push_back({d, std::move(zone), parent, transition});
  };
  SymbolicState init = graph.initial();
  if (init.zone.is_empty()) return out;
  admit(init.discrete, std::move(init.zone), none, 0);
  std::vector<Successor> successors;
  for (std::uint32_t k = 0; k < nodes.size(); ++k) {
    if (nodes[k].covered) continue;
    if (max_states && live.live() > max_states) {
      out.limit = true;
      break;
    }
    ++out.explored;
    const DiscreteId d = nodes[k].discrete;
    zones::Federation before(nodes[k].zone);
    if (goal) before.subtract(graph.evaluate(*goal, d));
    if (before.is_empty()) continue;
    SearchOutcome::Found found = SearchOutcome::Found::nothing;
    if (goals.stay_violation && stay) {
      zones::Federation violating = before;
      violating.intersect(graph.evaluate(*stay, d, true));
      if (!violating.is_empty()) found = SearchOutcome::Found::stay_violation;
    }
    const auto location = graph.store().locations(d)[static_cast<std::size_t>(controller)];
    if (found == SearchOutcome::Found::nothing && goals.domain_violation &&
        (location == decide || location == advance)) {
      zones::Federation stuck = graph.deadlocked(d, nodes[k].zone);
      stuck.intersect(before);
      if (!stuck.is_empty()) found = SearchOutcome::Found::domain_violation;
    }
    if (found == SearchOutcome::Found::nothing && !owed.empty()) {
      auto it = owed.find(location);
      const bool moved =
          moved_slot >= 0 && graph.store().variables(d)[static_cast<std::size_t>(moved_slot)] != 0;
      if (it != owed.end() && !moved)
        for (const auto& o : it->second) {
          zones::Federation missing = before;
          missing.intersect(o.points);
          if (missing.is_empty()) continue;
          missing.subtract(o.moves);
          if (!missing.is_empty()) {
            found = o.obligation->strict_bound ? SearchOutcome::Found::strict_bound
                                               : SearchOutcome::Found::obligation;
            if (o.obligation->strict_bound)
              out.bound =
                  o.obligation->bound + " in " + o.obligation->location + " at " + graph.describe_discrete(d);
            break;
          }
        }
    }
    if (found != SearchOutcome::Found::nothing) {
      out.found = found;
      std::vector<std::uint32_t> path;
      for (std::uint32_t at = k; at != none; at = nodes[at].parent) path.push_back(at);
      out.trace = "path to the violation:\n";
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        const Node& n = nodes[*it];
        if (n.parent != none)
          out.trace += "  --> " +
                       graph.describe_transition(graph.transitions(nodes[n.parent].discrete)[n.transition]) +
                       "\n";
        out.trace += "  " + graph.describe_discrete(n.discrete) + "  [" + graph.describe_zone(n.zone) + "]\n";
      }
      break;
    }
    for (const zones::DBM& part : before) {
      successors.clear();
      graph.successors(d, part, successors);
      for (auto& s : successors) admit(s.target, std::move(s.zone), k, s.transition);
    }
  }
  out.stored = live.live();
  return out;
}

}  // namespace

RecheckResult recheck(const ClosedLoop& loop, const RecheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  models::Diagnostics diagnostics;
  lang::CheckedSystem system = lang::check_network(loop.network, diagnostics);
  if (diagnostics.has_errors()) {
    RecheckResult result;
    result.reason = "the closed loop does not type-check: " + first_error(diagnostics);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  RecheckResult result = recheck_checked(loop, system, options);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

RecheckResult recheck_checked(const ClosedLoop& loop, lang::CheckedSystem& system,
                              const RecheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RecheckResult result;
  auto finish = [&]() {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  models::Diagnostics diagnostics;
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

  // All searches of the states before the goal are one search.
  std::vector<std::size_t> searched;
  SearchGoals goals;
  for (std::size_t k = 0; k < loop.queries.size(); ++k) {
    const RecheckQuery& q = loop.queries[k];
    if (q.method != RecheckQuery::Method::before_goal) continue;
    searched.push_back(k);
    goals.stay_violation |= q.stay_violation;
    goals.domain_violation |= q.domain_violation;
    if (q.obligations) goals.obligations = &loop;
  }
  if (!searched.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    SearchOutcome o;
    try {
      o = search_before_goal(system, stay ? &*stay : nullptr, goal ? &*goal : nullptr, controller, goals,
                             options.max_states);
    } catch (const ModelError& e) {
      result.status = RecheckResult::Status::failed;
      result.reason =
          "'" + brief(loop.queries[searched.front()].formula) + "' could not be checked: " + e.what();
      for (auto k : searched) result.checks.push_back({loop.queries[k], "", 0, 0});
      return finish();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Which query the violation belongs to.
    auto owner = [&](const RecheckQuery& q) {
      switch (o.found) {
        case SearchOutcome::Found::stay_violation:
          return q.stay_violation;
        case SearchOutcome::Found::domain_violation:
          return q.domain_violation;
        case SearchOutcome::Found::obligation:
        case SearchOutcome::Found::strict_bound:
          return q.obligations;
        case SearchOutcome::Found::nothing:
          break;
      }
      return false;
    };
    for (auto k : searched) {
      const RecheckQuery& q = loop.queries[k];
      const bool failed = owner(q);
      result.checks.push_back({q,
                               o.limit  ? "limit"
                               : failed ? "not satisfied"
                                        : "satisfied",
                               o.stored, seconds});
      if (failed && result.status == RecheckResult::Status::passed) {
        result.trace = o.trace;
        if (o.found == SearchOutcome::Found::strict_bound) {
          result.status = RecheckResult::Status::refused;
          result.reason =
              "cannot export the controller exactly: the strategy must act strictly before a bound (" +
              o.bound +
              ") inside an open time interval; only a strict invariant could force that, which "
              "UPPAAL-TIGA refuses and UPPAAL warns about";
        } else {
          result.status = RecheckResult::Status::failed;
          result.reason = "before the goal, " + q.meaning + " fails";
        }
      }
    }
    result.explored += o.explored;
    result.stored += o.stored;
    if (o.limit) {
      result.status = RecheckResult::Status::limit_reached;
      result.reason = "the search of the closed loop's states stopped: more than " +
                      std::to_string(options.max_states) + " states";
      return finish();
    }
    if (!result.passed()) return finish();
  }

  for (std::size_t k = 0; k < loop.queries.size(); ++k) {
    if (loop.queries[k].method != RecheckQuery::Method::model_checker) continue;
    CheckOptions check_options;
    check_options.max_states = options.max_states;
    // A closed loop's discrete states are expanded with several zones each
    // (the controller's pieces, the observers' comparisons), and computing
    // their transitions means evaluating the guards of the controller's
    // edges and the plant's guarded copies: cached, the fresh observers'
    // check of TACoS's railroad took 3.7 s instead of 11.9 s.
    check_options.cache_transitions = true;
    RecheckResult::Check check;
    check.query = loop.queries[k];
    // Most states of a closed loop are zero-time bookkeeping (the observers'
    // evaluation chains, Decide): 95% of those of the fresh observers' check
    // on TACoS's robot with camera. They are checked but not stored, and
    // their zones are dropped once expanded; a failure is searched again
    // with every zone kept for its trace.
    check_options.store_committed = false;
    check_options.want_trace = false;
    CheckResult r;
    try {
      r = check_query(system, checked[compiled_index[k]], check_options);
      if (r.verdict == Verdict::not_satisfied) {
        check_options.want_trace = true;
        r = check_query(system, checked[compiled_index[k]], check_options);
      }
    } catch (const ModelError& e) {
      result.status = RecheckResult::Status::failed;
      result.reason = "'" + brief(check.query.formula) + "' could not be checked: " + e.what();
      result.checks.push_back(check);
      break;
    }
    check.states = r.statistics.stored;
    check.seconds = r.statistics.seconds;
    result.explored += r.statistics.explored;
    result.stored += r.statistics.stored;
    if (r.verdict == Verdict::satisfied) {
      check.verdict = "satisfied";
      result.checks.push_back(check);
      continue;
    }
    if (r.verdict == Verdict::limit_reached) {
      check.verdict = "limit";
      result.status = RecheckResult::Status::limit_reached;
      result.reason = "'" + brief(check.query.formula) + "' undecided: " + r.limit->message;
    } else {
      check.verdict = "not satisfied";
      result.status = RecheckResult::Status::failed;
      result.reason =
          "'" + brief(check.query.formula) + "' is not satisfied (" + check.query.meaning + " fails)";
      if (r.trace) result.trace = trace_text(system, *r.trace);
    }
    result.checks.push_back(check);
    break;
  }
  return finish();
}

}  // namespace gotiga::solver::game
