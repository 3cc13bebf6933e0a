// Diagnostic traces: the symbolic path, and one concrete timed run along it
// with exact rational delays (backward-refined sets, then forward choice).

#include <numeric>

#include "checker/search_support.hpp"

namespace gotiga::solver::detail {

using zones::Bound;
using zones::DBM;
using zones::Federation;

namespace {

TraceState trace_state(const ZoneGraph& graph, DiscreteId state) {
  const auto locations = graph.store().locations(state);
  const auto variables = graph.store().variables(state);
  return {{locations.begin(), locations.end()}, {variables.begin(), variables.end()}};
}

const std::vector<EdgeInstance>& edges_of(ZoneGraph& graph, const PathStep& from, const PathStep& to) {
  return graph.transitions(from.discrete)[to.transition].edges;
}

}  // namespace

std::vector<SymbolicTraceStep> symbolic_trace(ZoneGraph& graph, const std::vector<PathStep>& path) {
  std::vector<SymbolicTraceStep> out;
  for (std::size_t k = 0; k < path.size(); ++k) {
    out.push_back({k > 0 ? edges_of(graph, path[k - 1], path[k]) : std::vector<EdgeInstance>{}, false,
                   trace_state(graph, path[k].discrete), path[k].zone});
  }
  return out;
}

namespace {

// A valuation with a common denominator.
struct Point {
  std::vector<std::int64_t> numerators;
  std::int64_t denominator = 1;
  void scale(std::int64_t f) {
    for (auto& n : numerators) n *= f;
    denominator *= f;
  }
};

Rational rational(std::int64_t n, std::int64_t d) {
  const std::int64_t g = std::gcd(n < 0 ? -n : n, d);
  return {n / g, d / g};
}

constexpr std::int64_t max_denominator = std::int64_t{1} << 40;

// A delay (numerator over p.denominator) taking p into `zone`, if any; may
// refine p's denominator.
std::optional<std::int64_t> delay_into(Point& p, const DBM& zone, bool delay_allowed) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::int64_t D = p.denominator;
    // lo ≺ d ≺ hi in numerator units.
    std::int64_t lo = 0, hi = INT64_MAX;
    bool lo_strict = false, hi_strict = false;
    for (std::uint32_t k = 1; k < zone.dimension(); ++k) {
      const Bound up = zone.at(k, 0), low = zone.at(0, k);
      if (!up.is_infinite()) {
        const std::int64_t h = std::int64_t{up.constant()} * D - p.numerators[k];
        if (h < hi || (h == hi && up.is_strict())) {
          hi = h;
          hi_strict = up.is_strict();
        }
      }
      if (!low.is_infinite()) {
        const std::int64_t l = -std::int64_t{low.constant()} * D - p.numerators[k];
        if (l > lo || (l == lo && low.is_strict())) {
          lo = l;
          lo_strict = low.is_strict();
        }
      }
    }
    if (!delay_allowed) {
      if (lo > 0 || (lo == 0 && lo_strict)) return std::nullopt;
      hi = std::min<std::int64_t>(hi, 0);
      if (hi < 0 || (hi == 0 && hi_strict)) return std::nullopt;
      return zone.contains(p.numerators, D) ? std::optional<std::int64_t>(0) : std::nullopt;
    }
    if (hi < lo || (hi == lo && (hi_strict || lo_strict))) return std::nullopt;
    std::optional<std::int64_t> d;
    if (!lo_strict) {
      d = lo;
    } else if (hi == INT64_MAX || hi - lo >= 2) {
      d = lo + 1;
    } else if (hi - lo == 1 && !hi_strict) {
      d = hi;
    }
    if (d) {
      std::vector<std::int64_t> moved = p.numerators;
      for (std::size_t k = 1; k < moved.size(); ++k) moved[k] += *d;
      if (!zone.contains(moved, D)) return std::nullopt;  // a diagonal constraint excludes p
      return d;
    }
    if (p.denominator * 2 > max_denominator) return std::nullopt;
    p.scale(2);
  }
  return std::nullopt;
}

}  // namespace

void concrete_trace(ZoneGraph& graph, const std::vector<PathStep>& path, const Federation& goal,
                    Trace& trace) {
  const std::uint32_t dim = graph.dimension();
  const std::size_t n = path.size();
  // before[k]: points of state k (after its delay) from which the rest of the path reaches the goal.
  std::vector<Federation> before(n, Federation(dim));
  before[n - 1] = goal;
  for (std::size_t k = n - 1; k > 0; --k) {
    Federation entry = before[k];
    if (graph.delay_allowed(path[k].discrete)) {
      entry.down();
      entry.intersect(graph.invariant(path[k].discrete));
    }
    const Transition& t = graph.transitions(path[k - 1].discrete)[path[k].transition];
    before[k - 1] = graph.predecessor(t, entry);
    if (before[k - 1].is_empty()) {
      trace.concrete_run = ConcreteRun::no_run;
      return;
    }
  }
  Point p;
  p.numerators.assign(dim, 0);
  auto clocks = [&] {
    std::vector<Rational> out;
    for (std::uint32_t k = 1; k < dim; ++k) out.push_back(rational(p.numerators[k], p.denominator));
    return out;
  };
  trace.initial_clocks = clocks();
  for (std::size_t k = 0; k < n; ++k) {
    const bool delay = graph.delay_allowed(path[k].discrete);
    std::optional<std::int64_t> d;
    for (const DBM& z : before[k]) {
      d = delay_into(p, z, delay);
      if (d) break;
    }
    if (!d) {
      trace.concrete.clear();
      trace.concrete_run = ConcreteRun::no_delay;
      return;
    }
    for (std::uint32_t c = 1; c < dim; ++c) p.numerators[c] += *d;
    ConcreteTraceStep step;
    step.delay = rational(*d, p.denominator);
    if (k + 1 < n) {
      const Transition& t = graph.transitions(path[k].discrete)[path[k + 1].transition];
      for (const auto& r : t.resets)
        p.numerators[static_cast<std::size_t>(r.clock)] = std::int64_t{r.value} * p.denominator;
      step.transition = t.edges;
      step.state = trace_state(graph, path[k + 1].discrete);
    } else {
      step.state = trace_state(graph, path[k].discrete);
    }
    step.clocks = clocks();
    trace.concrete.push_back(std::move(step));
  }
  trace.concrete_run = ConcreteRun::given;
}

}  // namespace gotiga::solver::detail
