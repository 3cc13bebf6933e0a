#include "gotiga/report/synthesis_strategy.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "gotiga/exporters/dot.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/report/strategy.hpp"
#include "gotiga/synthesis/strategy.hpp"
#include "gotiga/synthesis/strategy_reach.hpp"

namespace gotiga::report {

namespace lang = models::language;
namespace game = solver::game;
using synthesis::Game;
using synthesis::TemplateOrigin;

namespace {

// "{RAt(m1), At(o1,m2)} <remainder>" -> "{RAt(m1), At(o1,m2)}".
std::string fluents_of(const std::string& configuration) {
  if (configuration.empty() || configuration[0] != '{') return "";
  const auto close = configuration.find('}');
  return close == std::string::npos ? "" : configuration.substr(0, close + 1);
}

// What a process's edge does, in the user's words: its comment (the PTA puts
// the program step there, "s_goto(m1,m2)"; platform authors usually name the
// action there too), else source->target.
std::string move_name(const lang::CheckedSystem& system, const solver::EdgeInstance& e) {
  const lang::Process& p = system.processes[static_cast<std::size_t>(e.process)];
  const lang::CheckedEdge& edge = p.edges[e.edge];
  std::string comment = edge.document ? edge.document->comments.text : "";
  while (!comment.empty() && (comment.back() == '\n' || comment.back() == ' ')) comment.pop_back();
  const std::string route = p.locations[static_cast<std::size_t>(edge.source)].name + "->" +
                            p.locations[static_cast<std::size_t>(edge.target)].name;
  if (!comment.empty() && comment.find('\n') == std::string::npos) return p.name + ": " + comment;
  return p.name + ": " + route;
}

bool made_from(const Game& g, const lang::Process& p, TemplateOrigin origin) {
  return p.template_index >= 0 && g.template_origins()[static_cast<std::size_t>(p.template_index)] == origin;
}

bool is_observer(const Game& g, const lang::Process& p) {
  return made_from(g, p, TemplateOrigin::observer);
}

std::string state_line(solver::ZoneGraph& graph, const Game& g, solver::DiscreteId d) {
  const lang::CheckedSystem& system = g.system();
  const auto locations = graph.store().locations(d);
  const auto values = graph.store().variables(d);
  std::string line;
  for (std::size_t i = 0; i < system.processes.size(); ++i) {
    const lang::Process& p = system.processes[i];
    if (is_observer(g, p)) continue;
    const lang::CheckedLocation& l = p.locations[static_cast<std::size_t>(locations[i])];
    std::string part = p.name + " " + l.name;
    if (made_from(g, p, TemplateOrigin::program) && l.document) {
      const std::string fluents = fluents_of(l.document->comment);
      if (!fluents.empty()) part += " " + fluents;
      if (l.document->comment.find("(final)") != std::string::npos) part += " (final)";
    }
    line += (line.empty() ? "" : " | ") + part;
  }
  const std::set<std::string> shown(g.platform_globals().begin(), g.platform_globals().end());
  std::string vars;
  for (std::size_t v = 0; v < system.variables.size(); ++v) {
    const lang::Variable& var = system.variables[v];
    if (var.process >= 0 || !shown.count(var.name.substr(0, var.name.find('[')))) continue;
    vars += (vars.empty() ? "" : ", ") + var.name + "=" +
            (var.is_bool ? (values[v] ? "true" : "false") : std::to_string(values[v]));
  }
  if (!vars.empty()) line += " | " + vars;
  std::string obs;
  for (std::size_t i = 0; i < system.processes.size(); ++i) {
    const lang::Process& p = system.processes[i];
    if (!is_observer(g, p)) continue;
    const std::string& l = p.locations[static_cast<std::size_t>(locations[i])].name;
    if (l != "idle") obs += (obs.empty() ? "" : ", ") + p.name + " " + l;
  }
  if (!obs.empty()) line += " | " + obs;
  return line;
}

// The plant moves of a transition in the user's words ("Program: s_goto(m1,m2) + Arm: ...").
std::string moves_text(const Game& g, const solver::Transition& t) {
  std::string moves;
  for (const auto& e : t.edges) {
    const auto& p = g.system().processes[static_cast<std::size_t>(e.process)];
    if (is_observer(g, p)) continue;
    moves += (moves.empty() ? "" : " + ") + move_name(g.system(), e);
  }
  return moves;
}

// The states a user reads: reachable under the strategy, plant states only.
game::Strategy shown_states(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy,
                            std::size_t& omitted) {
  std::size_t unreachable = 0;
  const game::Strategy reachable = synthesis::reachable_states_only(graph, strategy, unreachable);
  const game::Strategy shown = synthesis::plant_states_only(graph, g, reachable, omitted);
  omitted += unreachable;
  return shown;
}

}  // namespace

ReadableStrategy readable_strategy(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy) {
  ReadableStrategy r;
  const game::Strategy shown = shown_states(graph, g, strategy, r.omitted);
  const bool controller = strategy.player == game::Strategy::Player::controller;
  // States that print identically (they differ only where the listing does
  // not look, e.g. in the observers' bookkeeping) are listed once.
  std::vector<std::pair<std::string, std::size_t>> blocks;  // text, how many states
  std::map<std::string, std::size_t> index;
  for (const auto& s : shown.states) {
    std::string block = state_line(graph, g, s.discrete) + "\n";
    const auto& transitions = graph.transitions(s.discrete);
    for (const auto& rule : s.rules) {
      const std::string zone = game::federation_text(graph, rule.zone);
      if (!rule.transition) {
        block += "  wait      while " + zone + "\n";
        continue;
      }
      const solver::Transition& t = transitions[*rule.transition];
      const char* verb = controller && !t.controllable ? "  (forced) "
                         : controller                  ? "  do        "
                                                       : "  env does  ";
      block += verb + moves_text(g, t) + "  when " + zone + "\n";
    }
    const auto [it, added] = index.emplace(block, blocks.size());
    if (added)
      blocks.emplace_back(std::move(block), 1);
    else
      ++blocks[it->second].second;
  }
  for (const auto& [block, count] : blocks) {
    ++r.states;
    r.text += "State " + std::to_string(r.states) +
              (count > 1 ? " (" + std::to_string(count) + " states alike)" : "") + ": " + block;
  }
  if (r.states == 0)
    r.text = controller ? "(no decision is needed)\n" : "(the initial state is already lost)\n";
  return r;
}

ReadableStrategy step_table(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy) {
  ReadableStrategy r;
  const game::Strategy shown = shown_states(graph, g, strategy, r.omitted);
  const bool controller = strategy.player == game::Strategy::Player::controller;
  const lang::CheckedSystem& system = g.system();
  std::int32_t program = -1;
  for (std::size_t i = 0; i < system.processes.size(); ++i)
    if (made_from(g, system.processes[i], TemplateOrigin::program)) program = static_cast<std::int32_t>(i);
  // One row per (program step, rest of the state, move): the program step is
  // the program's part of the state line, the rest is the platform's.
  struct Row {
    std::string step, platform, move, when;
  };
  std::map<std::int32_t, std::vector<Row>> rows;  // by program location, in the automaton's order
  std::set<std::array<std::string, 4>> listed;
  for (const auto& s : shown.states) {
    const std::string line = state_line(graph, g, s.discrete);
    const auto bar = line.find(" | ");
    const bool has_program = program >= 0;
    const std::string step = has_program ? line.substr(0, bar) : "";
    std::string platform = has_program ? (bar == std::string::npos ? "" : line.substr(bar + 3)) : line;
    for (auto k = platform.find(" | "); k != std::string::npos; k = platform.find(" | ", k))
      platform.replace(k, 3, ", ");  // " | " separates the table's columns
    const std::int32_t location = has_program ? graph.store().locations(s.discrete)[program] : 0;
    const auto& transitions = graph.transitions(s.discrete);
    for (const auto& rule : s.rules) {
      if (!rule.transition) continue;  // the table says when to act; waiting is the rest
      const solver::Transition& t = transitions[*rule.transition];
      if (t.controllable != controller) continue;  // forced moves happen anyway
      Row row{step, platform, moves_text(g, t), game::federation_text(graph, rule.zone)};
      if (listed.insert({row.step, row.platform, row.move, row.when}).second)
        rows[location].push_back(std::move(row));
    }
  }
  std::vector<Row> all;
  for (auto& [location, list] : rows)
    for (auto& row : list) all.push_back(std::move(row));
  const Row header{program >= 0 ? "program step" : "", "platform", controller ? "do" : "env does", "when"};
  std::size_t w0 = header.step.size(), w1 = header.platform.size(), w2 = header.move.size();
  for (const auto& row : all) {
    w0 = std::max(w0, row.step.size());
    w1 = std::max(w1, row.platform.size());
    w2 = std::max(w2, row.move.size());
  }
  auto padded = [](const std::string& s, std::size_t w) { return s + std::string(w - s.size(), ' '); };
  auto print = [&](const Row& row) {
    std::string text = program >= 0 ? padded(row.step, w0) + " | " : "";
    r.text += text + padded(row.platform, w1) + " | " + padded(row.move, w2) + " | " + row.when + "\n";
  };
  if (all.empty()) {
    r.text = controller ? "(no decision is needed)\n" : "(the initial state is already lost)\n";
    return r;
  }
  print(header);
  for (const auto& row : all) print(row);
  r.states = all.size();
  return r;
}

namespace {

// " | " separated state line -> one part per line.
std::string dot_lines(const std::string& line) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const auto bar = line.find(" | ", start);
    out += line.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
    if (bar == std::string::npos) break;
    out += "\n";
    start = bar + 3;
  }
  return out;
}

}  // namespace

std::string strategy_dot(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy) {
  std::size_t omitted = 0;
  const game::Strategy shown = shown_states(graph, g, strategy, omitted);
  std::map<solver::DiscreteId, const game::StateStrategy*> all, plant;
  for (const auto& s : strategy.states) all[s.discrete] = &s;
  for (const auto& s : shown.states) plant[s.discrete] = &s;
  // The observers step in zero time after each plant step: follow their
  // (deterministic) moves to the next plant state.
  auto next_plant_state = [&](solver::DiscreteId d) {
    for (int guard = 0; guard < 256 && !plant.count(d); ++guard) {
      auto it = all.find(d);
      if (it == all.end()) break;
      const game::StrategyRule* move = nullptr;
      for (const auto& r : it->second->rules)
        if (r.transition) move = &r;
      if (!move) break;
      d = graph.transitions(d)[*move->transition].target;
    }
    return d;
  };
  const bool controller = strategy.player == game::Strategy::Player::controller;
  std::string out =
      "digraph strategy {\n  rankdir=TB;\n  node [shape=box, fontsize=10];\n  edge [fontsize=9];\n";
  out += "  label=" +
         models::dot_quoted(controller ? "Strategy of the controller (dashed: the environment, forced)"
                                       : "Counter-strategy of the environment") +
         ";\n";
  std::set<solver::DiscreteId> drawn;
  auto node = [&](solver::DiscreteId d, const std::string& extra) {
    if (!drawn.insert(d).second) return;
    out += "  s" + std::to_string(d) +
           " [label=" + models::dot_quoted(dot_lines(state_line(graph, g, d)) + extra) +
           (plant.count(d) ? "" : ", style=rounded, peripheries=2") + "];\n";
  };
  for (const auto& s : shown.states) {
    std::string wait;
    for (const auto& r : s.rules)
      if (!r.transition) wait = "\nwait while " + game::federation_text(graph, r.zone);
    node(s.discrete, wait);
  }
  for (const auto& s : shown.states) {
    const auto& transitions = graph.transitions(s.discrete);
    for (const auto& r : s.rules) {
      if (!r.transition) continue;
      const solver::Transition& t = transitions[*r.transition];
      std::string moves;
      for (const auto& e : t.edges)
        if (!is_observer(g, g.system().processes[static_cast<std::size_t>(e.process)]))
          moves += (moves.empty() ? "" : " + ") + move_name(g.system(), e);
      const solver::DiscreteId target = next_plant_state(t.target);
      node(target, "");
      out += "  s" + std::to_string(s.discrete) + " -> s" + std::to_string(target) +
             " [label=" + models::dot_quoted(moves + "\nwhen " + game::federation_text(graph, r.zone)) +
             (t.controllable ? "" : ", style=dashed") + "];\n";
    }
  }
  return out + "}\n";
}

ReadableStrategy synthesis_strategy(solver::ZoneGraph& graph, const Game& g, const game::Strategy& strategy,
                                    const std::string& format) {
  if (format == "text") return readable_strategy(graph, g, strategy);
  if (format == "table") return step_table(graph, g, strategy);
  ReadableStrategy answer;
  if (format == "json") answer.text = strategy_json(graph, shown_states(graph, g, strategy, answer.omitted));
  if (format == "dot") answer.text = strategy_dot(graph, g, strategy);
  return answer;
}

std::vector<std::pair<std::string, std::string>> synthesis_dot_files(solver::ZoneGraph& graph,
                                                                     const synthesis::Game& game,
                                                                     const game::Strategy& strategy) {
  using synthesis::TemplateOrigin;
  std::vector<std::pair<std::string, std::string>> files;
  if (game.program())
    files.emplace_back("program.dot", exporters::to_dot(game.part(TemplateOrigin::program)));
  if (!game.inputs().platform_files.empty())
    files.emplace_back("platform.dot", exporters::to_dot(game.part(TemplateOrigin::platform)));
  if (!game.observers().observers.empty())
    files.emplace_back("observers.dot", exporters::to_dot(game.part(TemplateOrigin::observer)));
  files.emplace_back("strategy.dot", strategy_dot(graph, game, strategy));
  return files;
}

}  // namespace gotiga::report
