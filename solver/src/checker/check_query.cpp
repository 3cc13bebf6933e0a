// Dispatch of a checked query to the searches, verdicts and traces.

#include "checker/reachability.hpp"

namespace gotiga::solver {

namespace lang = models::language;
using zones::DBM;
using zones::Federation;

namespace {

Federation initial_point(ZoneGraph& graph, DiscreteId d) {
  DBM zero = DBM::zero(graph.dimension());
  zero.intersect(graph.invariant(d));
  return Federation(std::move(zero));
}

void refuse(const lang::CheckedQuery& q, const std::string& why) {
  throw ModelError(q.where, why);
}

}  // namespace

const char* trace_kind_name(TraceKind kind) {
  return kind == TraceKind::witness ? "witness" : "counterexample";
}

const char* path_ending_text(PathEnding ending) {
  switch (ending) {
    case PathEnding::none:
      break;
    case PathEnding::loop:
      return "infinite: the path returns to a state on it (loop)";
    case PathEnding::time_divergence:
      return "time diverges while the predicate holds";
    case PathEnding::deadlock:
      return "deadlock: no transition is enabled and time cannot pass";
    case PathEnding::invariant_deadlock:
      return "deadlock: no transition is enabled and the invariant stops time";
  }
  return "";
}

CheckResult check_query(const lang::CheckedSystem& system, const lang::CheckedQuery& query,
                        const CheckOptions& options) {
  using K = lang::QueryKind;
  if (lang::is_control_query(query.kind))
    refuse(query, std::string("'") + lang::query_kind_name(query.kind) +
                      "' is a timed-game query: solve it with `gotiga solve`, not `gotiga verify`");
  if (query.kind == K::unsupported)
    refuse(query, query.refusal.empty() ? "unsupported query kind" : query.refusal);
  const bool liveness =
      query.kind == K::E_always || query.kind == K::A_eventually || query.kind == K::leads_to;
  if (liveness && (query.uses_deadlock || query.p.has_deadlock || query.q.has_deadlock))
    refuse(query, std::string("'deadlock' in a ") + lang::query_kind_name(query.kind) +
                      " query is not supported (only in E<> and A[] queries)");

  ZoneGraphOptions graph_options;
  // LU abstraction preserves reachability; deadlock and liveness use the
  // (finer) maximal-bounds abstraction, a bisimulation up to the constants.
  graph_options.extrapolation = options.extrapolation.value_or(
      (liveness || query.uses_deadlock || query.p.has_deadlock) ? Extrapolation::max_bounds
                                                                : Extrapolation::lu_bounds);
  graph_options.extra_constraints = {&query.p, &query.q};
  graph_options.local_bounds = options.local_bounds;
  // E<> and A[] expand each stored zone once; TChecker-sized memory needs the
  // transitions recomputed rather than cached for every discrete state.
  graph_options.cache_transitions =
      options.cache_transitions.value_or(query.kind != K::E_reach && query.kind != K::A_safety);
  graph_options.max_successors = options.max_successors;
  CheckResult result;
  if (auto limit = select_limit_exceeded(system, graph_options.max_successors)) {
    result.verdict = Verdict::limit_reached;
    result.limit = SearchLimit{models::LimitKind::successors, "limit reached: " + *limit};
    return result;
  }
  ZoneGraph graph(system, graph_options);
  detail::SearchMonitor monitor(options);

  try {
    switch (query.kind) {
      case K::E_reach:
      case K::A_safety: {
        const bool safety = query.kind == K::A_safety;
        auto r =
            detail::find_reachable(graph, detail::predicate_goal(graph, query.p, safety), options, monitor);
        result.statistics = r.statistics;
        result.verdict = (r.found != safety) ? Verdict::satisfied : Verdict::not_satisfied;
        if (r.found && options.want_trace) {
          Trace t;
          t.kind = safety ? TraceKind::counterexample : TraceKind::witness;
          t.clock_names = graph.clock_names();
          t.symbolic = detail::symbolic_trace(graph, r.path);
          detail::concrete_trace(graph, r.path, *r.goal, t);
          result.trace = std::move(t);
        }
        break;
      }
      case K::E_always:
      case K::A_eventually: {
        const bool eventually = query.kind == K::A_eventually;
        detail::MaximalPathSearch search(graph, query.p, eventually, options, monitor);
        const DiscreteId d = graph.initial_discrete();
        const bool found = search.search(d, initial_point(graph, d));
        result.statistics = search.statistics();
        result.verdict = (found != eventually) ? Verdict::satisfied : Verdict::not_satisfied;
        if (found && options.want_trace) {
          Trace t;
          t.kind = eventually ? TraceKind::counterexample : TraceKind::witness;
          t.clock_names = graph.clock_names();
          t.symbolic = detail::symbolic_trace(graph, search.path());
          t.loop_start = search.loop_start();
          t.ending = search.ending();
          result.trace = std::move(t);
        }
        break;
      }
      case K::leads_to: {
        // p --> q  ≡  A[] (p imply A<> q): a reachable p-point from which a
        // maximal path avoids q forever is a counterexample.
        detail::MaximalPathSearch search(graph, query.q, true, options, monitor);
        std::vector<detail::PathStep> tail;
        std::int64_t loop = -1;
        PathEnding ending = PathEnding::none;
        auto goal = [&](DiscreteId d, const DBM& zone) {
          Federation start = graph.evaluate(query.p, d, false, &zone);
          start.intersect(zone);
          start.intersect(graph.invariant(d));
          if (!start.is_empty()) start.intersect(graph.evaluate(query.q, d, true, &zone));
          if (start.is_empty() || !search.search(d, start)) return Federation(graph.dimension());
          tail = search.path();
          loop = search.loop_start();
          ending = search.ending();
          return start;
        };
        auto r = detail::find_reachable(graph, goal, options, monitor);
        result.statistics = r.statistics;
        const auto live = search.statistics();
        result.statistics.explored += live.explored;
        result.statistics.stored += live.stored;
        result.statistics.discrete_states += live.discrete_states;
        result.verdict = r.found ? Verdict::not_satisfied : Verdict::satisfied;
        if (r.found && options.want_trace) {
          Trace t;
          t.kind = TraceKind::counterexample;
          t.clock_names = graph.clock_names();
          t.symbolic = detail::symbolic_trace(graph, r.path);
          // The maximal path avoiding q starts inside the last reached state.
          auto rest = detail::symbolic_trace(graph, tail);
          if (!rest.empty()) rest.front().from_previous_p_states = true;
          t.loop_start = loop >= 0 ? static_cast<std::int64_t>(t.symbolic.size()) + loop : -1;
          t.symbolic.insert(t.symbolic.end(), rest.begin(), rest.end());
          t.ending = ending;
          result.trace = std::move(t);
        }
        break;
      }
      default:
        refuse(query, "unsupported query kind");
    }
  } catch (const detail::LimitReached& limit) {
    result.verdict = Verdict::limit_reached;
    result.limit = SearchLimit{limit.kind, limit.message};
    result.statistics.explored = limit.explored;
    result.statistics.stored = limit.stored;
    result.statistics.memory_bytes = limit.memory_bytes;
  } catch (const models::ResourceLimit& limit) {  // the graph's expansion limit
    result.verdict = Verdict::limit_reached;
    result.limit = SearchLimit{limit.kind(), std::string("limit reached: ") + limit.what()};
  }
  result.statistics.seconds = monitor.seconds();
  result.statistics.memory_bytes = std::max(result.statistics.memory_bytes, graph.memory_bytes());
  return result;
}

}  // namespace gotiga::solver
