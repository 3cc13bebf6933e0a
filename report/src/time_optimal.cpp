#include "gotiga/report/time_optimal.hpp"

#include "gotiga/models/text.hpp"
#include "gotiga/report/strategy.hpp"
#include "gotiga/solver/game/strategy.hpp"

namespace gotiga::report {

using solver::game::SolvedTimeOptimal;

namespace {
std::string value_json(const SolvedTimeOptimal& solved);
}  // namespace

std::string optimal_time_text(const SolvedTimeOptimal& solved) {
  if (solved.limit) return "";
  const std::string clock_name = solver::game::elapsed_time;
  if (!solved.winning) {
    if (solved.bound)
      return "(Time-optimal: the controller cannot guarantee q within the bound u = " +
             std::to_string(*solved.bound) + "; times beyond u are not considered.)\n";
    return "(Time-optimal: the controller cannot guarantee q at all.)\n";
  }
  const std::string value = std::to_string(solved.value);
  if (solved.attained)
    return "Optimal time: " + value + " (attained: the strategy reaches q by time " + value +
           " in every run; no strategy guarantees q earlier; clock " + clock_name +
           " is the time since the start).\n";
  return "Optimal time: " + value + ", not attained (an infimum: q can be guaranteed by any time > " + value +
         " but not by " + value + "; the strategy reaches q before time " + std::to_string(solved.value + 1) +
         "; clock " + clock_name + " is the time since the start).\n";
}

std::string optimal_time_json(const SolvedTimeOptimal& solved) {
  std::string out = "\"optimal_time\": " + value_json(solved);
  out += ", \"time_bound\": " + (solved.bound ? std::to_string(*solved.bound) : std::string("null"));
  out += ", \"bounded_games\": " + std::to_string(solved.games);
  return out;
}

namespace {
std::string value_json(const SolvedTimeOptimal& solved) {
  if (!solved.winning) return "null";
  return "{\"value\": " + std::to_string(solved.value) +
         ", \"attained\": " + (solved.attained ? "true" : "false") + "}";
}
}  // namespace

std::string completion_time_text(const SolvedTimeOptimal& solved) {
  if (solved.limit) return "fastest     UNDECIDED: " + solved.limit->message + "\n";
  if (!solved.winning) return "";
  const std::string value = std::to_string(solved.value);
  if (solved.attained)
    return "fastest     the fastest controller completes the program by time " + value +
           " in every run; no controller guarantees completion earlier\n";
  return "fastest     completion can be guaranteed by any time after " + value + " but not by " + value +
         " (an infimum); the strategy shown completes before time " + std::to_string(solved.value + 1) + "\n";
}

std::string completion_time_json(const SolvedTimeOptimal& solved) {
  return "\"fastest\": " + value_json(solved);
}

ReadableStrategy fastest_strategy(solver::ZoneGraph& graph, const solver::game::Strategy& strategy,
                                  const std::string& format) {
  ReadableStrategy shown;
  shown.states = strategy.states.size();
  if (format == "text") shown.text = strategy_text(graph, strategy);
  if (format == "json") shown.text = strategy_json(graph, strategy);
  return shown;
}

std::string fastest_play_text(const SolvedTimeOptimal& solved,
                              const std::optional<solver::game::Rational>& latest_goal) {
  if (!solved.winning) return "";
  std::string out = "fastest: optimal time " + std::to_string(solved.value) +
                    (solved.attained ? " (attained)" : " (not attained: an infimum)");
  if (latest_goal)
    out += "; the latest run reached the goal at " + latest_goal->to_string() + ", " +
           (solved.attained ? "no run later than " + std::to_string(solved.value)
                            : "every run before " + std::to_string(solved.value + 1));
  return out + "\n";
}

QueryAnswer time_optimal_answer(const models::language::CheckedQuery& query, SolvedTimeOptimal& solved,
                                const std::string& strategy_format) {
  QueryAnswer answer;
  answer.query = &query;
  answer.states = solved.states;
  answer.seconds = solved.seconds;
  if (solved.limit) {
    answer.status = "limit";
    answer.message = solved.limit->message;
    return answer;
  }
  answer.status = solved.winning ? "satisfied" : "not_satisfied";
  answer.detail_text = optimal_time_text(solved);
  answer.detail_json = optimal_time_json(solved);
  if (!strategy_format.empty() && solved.solved.graph) {
    solver::ZoneGraph& graph = *solved.solved.graph;
    const solver::game::Strategy strategy = solver::game::extract_strategy(graph, solved.solved.result);
    if (strategy_format == "text") answer.strategy_text = strategy_text(graph, strategy);
    if (strategy_format == "dot") answer.strategy_text = strategy_dot(graph, strategy);
    answer.strategy_json = strategy_json(graph, strategy);
  }
  return answer;
}

}  // namespace gotiga::report
