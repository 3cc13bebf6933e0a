#include "gotiga/report/solve_counter_play.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "gotiga/models/text.hpp"
#include "gotiga/report/loss_explanation.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::report {

namespace game = solver::game;
using game::ClockValuation;
using game::Rational;

namespace {

constexpr const char* safety_fails = "the safety predicate p fails";
constexpr const char* goal_never = "the goal q is never reached";

Rational plus(const Rational& a, const Rational& b) {
  return Rational::of(a.num * b.den + b.num * a.den, a.den * b.den);
}
Rational minus(const Rational& a, const Rational& b) {
  return Rational::of(a.num * b.den - b.num * a.den, a.den * b.den);
}

bool less(const Rational& a, const Rational& b) {
  return a.num * b.den < b.num * a.den;
}

// `v` with every clock advanced by `delay`, on a common denominator.
ClockValuation shifted(const ClockValuation& v, const Rational& delay) {
  const std::int64_t d = std::lcm(v.denominator, delay.den);
  ClockValuation r{d, {}};
  for (std::size_t k = 0; k < v.numerators.size(); ++k)
    r.numerators.push_back(v.numerators[k] * (d / v.denominator) + (k ? delay.num * (d / delay.den) : 0));
  return r;
}

bool same(const ClockValuation& a, const ClockValuation& b) {
  if (a.numerators.size() != b.numerators.size()) return false;
  for (std::size_t k = 0; k < a.numerators.size(); ++k)
    if (a.numerators[k] * b.denominator != b.numerators[k] * a.denominator) return false;
  return true;
}

// The points of the delay from `v` by `delay` where a predicate with integer
// constants can change its value (every instant a clock reaches an integer)
// and one point inside each open interval between them, in order; the end
// point last.
std::vector<ClockValuation> delay_points(const ClockValuation& v, const Rational& delay) {
  std::vector<Rational> instants{Rational{}};
  for (std::size_t k = 1; k < v.numerators.size(); ++k) {
    const Rational c = v.clock(k);
    // The integers n with c < n < c + delay: at the instants n - c.
    for (std::int64_t n = c.num / c.den + 1; less(minus(Rational::of(n, 1), c), delay); ++n)
      instants.push_back(minus(Rational::of(n, 1), c));
  }
  instants.push_back(delay);
  std::sort(instants.begin(), instants.end(), less);
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  std::vector<ClockValuation> points;
  for (std::size_t i = 0; i < instants.size(); ++i) {
    if (i) {
      const Rational middle = plus(instants[i - 1], instants[i]);
      points.push_back(shifted(v, Rational::of(middle.num, 2 * middle.den)));
    }
    points.push_back(shifted(v, instants[i]));
  }
  return points;
}

// Re-simulates a counter-play on exact clocks against the model's guards,
// invariants and resets (the zone graph's per-edge semantics, the one the
// model checker explores), and against p and q: every point before the end
// keeps q false, and the end is where the query is lost. Returns why not, or
// "" when the play is confirmed.
class PlayChecker {
 public:
  PlayChecker(solver::ZoneGraph& graph, const game::Objective& objective)
      : graph_(graph), objective_(objective) {}

  std::string check(const game::PlayedRun& run, const std::string& violates) {
    if (run.initial != graph_.initial_discrete()) return "does not start in the initial state";
    for (std::size_t k = 1; k < run.initial_valuation.numerators.size(); ++k)
      if (run.initial_valuation.numerators[k] != 0) return "clocks do not start at 0";
    solver::DiscreteId state = run.initial;
    ClockValuation v = run.initial_valuation;
    Rational now;
    for (std::size_t i = 0; i < run.steps.size(); ++i) {
      const game::PlayedStep& step = run.steps[i];
      const std::string at = "step " + std::to_string(i + 1) + ": ";
      if (step.source != state) return at + "not from the state reached";
      if (plus(now, step.delay) != step.time) return at + "its time is not the previous time plus the delay";
      if (std::string why = delay_fails(state, v, step.delay); !why.empty()) return at + why;
      v = shifted(v, step.delay);
      const auto& transitions = graph_.transitions(state);
      if (step.transition >= transitions.size()) return at + "no such transition";
      const solver::Transition& t = transitions[step.transition];
      if (t.target != step.target) return at + "not to the transition's target";
      if (!game::contains(*t.guard, v)) return at + "the guard does not hold";
      const ClockValuation after = reset(v, t);
      if (!same(after, step.valuation)) return at + "the clocks after it are not the guard's resets";
      if (!game::contains(graph_.invariant(t.target), after))
        return at + "the target's invariant does not hold";
      state = t.target;
      v = after;
      now = step.time;
      if (holds_goal(state, v)) return at + "reaches q";
    }
    if (run.final_state != state) return "ends in another state";
    const Rational last = minus(run.end_time, now);
    if (last.num < 0) return "ends before its last step";
    if (std::string why = delay_fails(state, v, last); !why.empty()) return "final delay: " + why;
    v = shifted(v, last);
    if (!same(v, run.final_valuation)) return "the final clocks are not the last delay's";
    if (holds_goal(state, v)) return "q holds at the end";
    if (violates == safety_fails) return stay_fails(state, v) ? "" : "p holds at the end";
    // The goal is never reached: nobody can move and time cannot pass.
    for (const auto& t : graph_.transitions(state))
      if (game::contains(*t.guard, v) && game::contains(graph_.invariant(t.target), reset(v, t)))
        return "a transition is enabled at the end";
    if (graph_.delay_allowed(state) &&
        game::contains(graph_.invariant(state), shifted(v, Rational::of(1, 2 * v.denominator))))
      return "time can pass at the end";
    return "";
  }

 private:
  // Why a delay of `delay` from `v` in `state` is not allowed, or "". A
  // delay that keeps q false at every point but the end.
  std::string delay_fails(solver::DiscreteId state, const ClockValuation& v, const Rational& delay) {
    if (delay.num < 0) return "negative delay";
    if (delay.num > 0 && !graph_.delay_allowed(state)) return "time passes where it cannot";
    const std::vector<ClockValuation> points = delay_points(v, delay);
    // Invariants are convex: the two ends suffice; q is checked at every point that can differ.
    if (!game::contains(graph_.invariant(state), points.front()) ||
        !game::contains(graph_.invariant(state), points.back()))
      return "the invariant does not hold during the delay";
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      if (holds_goal(state, points[i])) return "q holds during the delay";
    return "";
  }

  ClockValuation reset(ClockValuation v, const solver::Transition& t) const {
    for (const auto& r : t.resets) v.numerators[static_cast<std::size_t>(r.clock)] = r.value * v.denominator;
    return v;
  }

  // q at a point (no q: false).
  bool holds_goal(solver::DiscreteId state, const ClockValuation& v) {
    return objective_.goal && game::contains(graph_.evaluate(*objective_.goal, state), v);
  }
  // p fails at a point (no p: p is true).
  bool stay_fails(solver::DiscreteId state, const ClockValuation& v) {
    return objective_.stay && game::contains(graph_.evaluate(*objective_.stay, state, true), v);
  }

  solver::ZoneGraph& graph_;
  const game::Objective& objective_;
};

std::string state_text(solver::ZoneGraph& graph, solver::DiscreteId state, const ClockValuation& v) {
  const std::string clocks = game::describe_valuation(graph, v);
  return graph.describe_discrete(state) + (clocks.empty() ? "" : " " + clocks);
}

SolveCounterPlay counter_play_of(solver::ZoneGraph& graph, const game::PlayedRun& run,
                                 const std::string& violates, std::uint64_t seed) {
  const auto& system = graph.system();
  SolveCounterPlay c;
  c.violates = violates;
  c.seed = seed;
  c.start = state_text(graph, run.initial, run.initial_valuation);
  for (const auto& step : run.steps) {
    SolveCounterPlayStep s;
    s.time = step.time;
    for (const auto& e : graph.transitions(step.source)[step.transition].edges) {
      const auto& process = system.processes[static_cast<std::size_t>(e.process)];
      const auto& edge = process.edges[static_cast<std::size_t>(e.edge)];
      s.moves.push_back({step.by_controller, process.name,
                         process.locations[static_cast<std::size_t>(edge.source)].name,
                         process.locations[static_cast<std::size_t>(edge.target)].name, ""});
    }
    s.state = state_text(graph, step.target, step.valuation);
    c.steps.push_back(std::move(s));
  }
  c.end_time = run.end_time;
  c.end_state = state_text(graph, run.final_state, run.final_valuation);
  return c;
}

}  // namespace

SolveLossExplanation explain_lost_query(solver::ZoneGraph& graph, const game::Objective& objective,
                                        const game::GameResult& result,
                                        const SolveExplanationOptions& options) {
  SolveLossExplanation explanation;
  const game::Strategy strategy = game::extract_strategy(graph, result);
  game::CounterStrategyPlayer player(graph, objective, result, strategy);
  game::CounterPlayOptions play_options;
  play_options.max_steps = options.max_steps;
  PlayChecker checker(graph, objective);
  std::optional<game::CounterPlay> best;
  std::uint64_t best_seed = 0;
  std::size_t rejected = 0;
  std::string first_rejection;
  const game::SeededPlayCounts counts = game::play_seeded(
      player, play_options, options.plays, options.max_total_steps,
      [&](std::uint64_t seed, game::CounterPlay& play) {
        if (game::refutes_verdict(play.outcome)) {
          explanation.unconfirmed = game::refutation_text(seed, play);
          explanation.refuted = true;
          return false;
        }
        // Only a play the environment has won explains the loss.
        if (!game::environment_won(play)) return true;
        const bool violated = play.outcome == game::CounterPlayOutcome::violated;
        const std::string why = checker.check(play.run, violated ? safety_fails : goal_never);
        if (!why.empty()) {
          if (first_rejection.empty()) first_rejection = "seed " + std::to_string(seed) + ": " + why;
          ++rejected;
          return true;
        }
        // The shortest play, then the lowest seed.
        if (!best || play.run.steps.size() < best->run.steps.size()) {
          best = std::move(play);
          best_seed = seed;
        }
        return true;
      });
  explanation.plays = counts.plays;
  if (explanation.refuted) return explanation;
  if (best) {
    explanation.counter_play = counter_play_of(
        graph, best->run, best->outcome == game::CounterPlayOutcome::violated ? safety_fails : goal_never,
        best_seed);
  } else {
    explanation.unconfirmed =
        "none of " + std::to_string(explanation.plays) + " counter-plays was confirmed by re-simulation (" +
        std::to_string(counts.cut) + " cut at " + std::to_string(options.max_steps) + " steps, " +
        std::to_string(counts.zeno) + " Zeno, " + std::to_string(rejected) + " rejected" +
        (first_rejection.empty() ? "" : ", first: " + first_rejection) + ")";
  }
  return explanation;
}

std::string solve_loss_text(const SolveLossExplanation& loss) {
  std::ostringstream out;
  if (!loss.counter_play) {
    out << "counter-play none printed: " << loss.unconfirmed << "\n";
    return out.str();
  }
  const SolveCounterPlay& c = *loss.counter_play;
  out << "counter-play " << c.violates << " (t=" << c.end_time.to_string()
      << "); one play of the environment's counter-strategy (seed " << c.seed << " of " << loss.plays
      << "), confirmed by re-simulating it on exact clocks against the model:\n";
  out << "  0. t=0 start " << c.start << "\n";
  for (std::size_t k = 0; k < c.steps.size(); ++k) {
    const auto& s = c.steps[k];
    out << "  " << k + 1 << ". t=" << s.time.to_string() << " " << s.state << "\n";
    for (const auto& m : s.moves) out << "       " << move_text(m) << "\n";
  }
  out << "  end: t=" << c.end_time.to_string() << " " << c.end_state << "   <- "
      << (c.violates == safety_fails ? "p fails here"
                                     : "nobody can move and time cannot pass; q does not hold")
      << "\n";
  return out.str();
}

std::string solve_loss_json(const SolveLossExplanation& loss) {
  std::ostringstream j;
  j << "\"counter_play\": ";
  if (!loss.counter_play) {
    j << "null, \"counter_play_note\": " << models::json_quoted(loss.unconfirmed);
    return j.str();
  }
  const SolveCounterPlay& c = *loss.counter_play;
  j << "{\"violates\": " << models::json_quoted(c.violates) << ", \"seed\": " << c.seed
    << ", \"plays\": " << loss.plays
    << ", \"confirmed_by\": [\"exact_resimulation\"], \"start\": " << models::json_quoted(c.start)
    << ", \"steps\": [";
  for (std::size_t k = 0; k < c.steps.size(); ++k) {
    const auto& s = c.steps[k];
    j << (k ? ", " : "") << "{\"time\": " << models::json_quoted(s.time.to_string()) << ", \"moves\": [";
    for (std::size_t i = 0; i < s.moves.size(); ++i) j << (i ? ", " : "") << move_json(s.moves[i]);
    j << "], \"state\": " << models::json_quoted(s.state) << "}";
  }
  j << "], \"end\": {\"time\": " << models::json_quoted(c.end_time.to_string())
    << ", \"state\": " << models::json_quoted(c.end_state) << "}}";
  return j.str();
}

}  // namespace gotiga::report
