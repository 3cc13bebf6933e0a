// The closed loop plant ∥ Controller for a won game (docs/controller.md).

#include "gotiga/solver/game/controller.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "controller_plant.hpp"

namespace gotiga::solver::game {

using namespace controller_detail;

namespace {

namespace lang = models::language;
using zones::Bound;
using zones::DBM;
using zones::Federation;

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string s;
  for (std::size_t k = 0; k < parts.size(); ++k) s += (k ? separator : std::string()) + parts[k];
  return s;
}

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The objective's predicates as text: from the formula where it is one
// predicate, otherwise from the compiled constraint's source text.
std::string predicate_text(const Objective& objective, bool goal) {
  const std::string& f = objective.text;
  if (goal && !objective.stay) {
    const auto at = f.find("A<>");
    if (at != std::string::npos) return trimmed(f.substr(at + 3));
  }
  if (!goal && !objective.goal) {
    const auto at = f.find("A[]");
    if (at != std::string::npos) return trimmed(f.substr(at + 3));
  }
  const auto* c = goal ? objective.goal : objective.stay;
  return c ? trimmed(c->text) : std::string();
}

// The DBM with every entry rewritten by f(i, j, bound), closed again.
template <typename F>
DBM rewritten(const DBM& zone, F f) {
  const auto n = zone.dimension();
  std::vector<Bound> matrix(std::size_t{n} * n, Bound::infinity());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j) matrix[i * n + j] = f(i, j, zone.at(i, j));
  return DBM::from_bounds(n, matrix);
}

Bound weakened(Bound b) {
  return b.is_infinite() ? b : Bound::from_raw(b.raw() | 1);
}
Bound strictened(Bound b) {
  return b.is_infinite() ? b : Bound::from_raw(b.raw() & ~1);
}

// Topological closure (every bound non-strict).
DBM closure(const DBM& zone) {
  return rewritten(zone, [](std::uint32_t i, std::uint32_t j, Bound b) { return i == j ? b : weakened(b); });
}

// {v : v + ε ∈ zone for all small ε > 0}: lower bounds closed, upper bounds
// strict, differences unchanged (delay does not change them).
DBM just_before(const DBM& zone) {
  return rewritten(zone, [](std::uint32_t i, std::uint32_t j, Bound b) {
    if (i == j) return b;
    if (i == 0) return weakened(b);
    if (j == 0) return strictened(b);
    return b;
  });
}

Federation just_before(const Federation& f) {
  Federation out(f.dimension());
  for (const DBM& z : f) {
    DBM p = just_before(z);
    if (!p.is_empty()) out.add(std::move(p));
  }
  return out;
}

struct Rule {
  std::optional<std::uint32_t> transition;
  Federation zone;
};

struct Plan {
  DiscreteId discrete = 0;
  std::vector<Rule> rules;
  Federation won;
  Federation domain;
  explicit Plan(std::uint32_t dimension) : won(dimension), domain(dimension) {}
};

class Builder {
 public:
  Builder(ZoneGraph& graph, const GameResult& result, const Strategy& strategy, const Objective& objective,
          const ControllerOptions& options)
      : graph_(graph),
        result_(result),
        strategy_(strategy),
        objective_(objective),
        options_(options),
        system_(graph.system()),
        dimension_(graph.dimension()) {}

  ClosedLoop build();

 private:
  std::string state_test(DiscreteId d) const;
  // The zone as a guard over the names visible everywhere. Difference
  // constraints that every reachable valuation of the state satisfies anyway
  // (they hold on the explored zones) are left out: with them UPPAAL and the
  // checker would have to run without extrapolation.
  std::string zone_text(const DBM& zone, DiscreteId d);
  std::string federation_text(const Federation& federation, DiscreteId d) {
    if (federation.is_empty()) return "false";
    std::vector<std::string> parts;
    for (const DBM& z : federation) {
      const std::string t = zone_text(z, d);
      if (t == "true") return "true";
      parts.push_back("(" + t + ")");
    }
    return join(parts, " || ");
  }
  const Federation& explored(DiscreteId d);
  std::string conjunction(std::vector<std::string> parts) const {
    std::vector<std::string> kept;
    for (auto& p : parts)
      if (!p.empty() && p != "true") kept.push_back(std::move(p));
    return kept.empty() ? std::string() : join(kept, " && ");
  }
  std::string location(const std::string& name, bool committed, bool urgent, const std::string& invariant,
                       const std::string& comment);
  void edge(const std::string& source, const std::string& target, const std::string& guard,
            const std::string& sync, const std::string& update);
  void plan_states();
  void encode_delay_state(const Plan& plan);
  void encode_instant_state(const Plan& plan);
  // Where the controller stops time (urgent take location, bound of a wait
  // zone) it relies on a move: "at `points` of `location`, one of `moves` is
  // enabled" becomes part of a recheck query.
  void obligation(const std::string& location_id, DiscreteId d, const Federation& points,
                  const Federation& moves);
  void classify_edges();
  void check_restriction_exact(const Plan& plan);
  void copy_controllable_moves(const Plan& plan);
  std::string process_of(std::int32_t p) const { return system_.processes[static_cast<std::size_t>(p)].name; }

  ZoneGraph& graph_;
  const GameResult& result_;
  const Strategy& strategy_;
  const Objective& objective_;
  const ControllerOptions& options_;
  const lang::CheckedSystem& system_;
  std::uint32_t dimension_;
  bool reachability_ = true;
  PlantNames names_;
  std::vector<Plan> plans_;
  models::Template controller_;
  std::string decide_, advance_, won_, passive_;
  bool uses_soon_clock_ = false;
  std::size_t location_count_ = 0, edge_count_ = 0, copies_ = 0;
  std::vector<ControllerObligation> obligations_;
  std::vector<std::string> obligation_texts_;  // the first few, as an UPPAAL query
  int pieces_ = 0;                             // numbers the controller's W/T/S locations
  std::map<DiscreteId, Federation> explored_;
  // (process, edge) of controllable edges that also take part in environment moves: never restricted.
  std::set<std::pair<std::int32_t, std::int32_t>> free_;
  bool free_controllable_ = false;
  // Guarded copies per (template, document edge).
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<models::Edge>> copies_by_edge_;
};

std::string Builder::state_test(DiscreteId d) const {
  std::vector<std::string> parts;
  const auto locations = graph_.store().locations(d);
  for (std::size_t p = 0; p < locations.size(); ++p)
    parts.push_back(names_.location[p] + " == " + std::to_string(locations[p]));
  const auto values = graph_.store().variables(d);
  for (std::size_t v = 0; v < values.size(); ++v) {
    const auto& variable = system_.variables[v];
    const std::string& name = names_.variable[v];
    if (variable.is_bool && variable.process < 0)
      parts.push_back(values[v] ? name : "!" + name);
    else
      parts.push_back(name + " == " + std::to_string(values[v]));
  }
  return join(parts, " && ");
}

std::string Builder::location(const std::string& name, bool committed, bool urgent,
                              const std::string& invariant, const std::string& comment) {
  models::Location l;
  l.id = std::string(prefix) + "ctl" + std::to_string(location_count_++);
  l.name = models::Text{name, std::nullopt, {}, true};
  l.internal_name = name;
  l.committed = committed;
  l.urgent = urgent;
  l.invariant.text = invariant;
  l.comment = comment;
  controller_.locations.push_back(std::move(l));
  return controller_.locations.back().id;
}

void Builder::edge(const std::string& source, const std::string& target, const std::string& guard,
                   const std::string& sync, const std::string& update) {
  models::Edge e;
  e.source = source;
  e.target = target;
  e.guard.text = guard;
  e.synchronisation.text = sync;
  e.assignment.text = update;
  controller_.edges.push_back(std::move(e));
  ++edge_count_;
}

// The valuations the closed loop can reach, per discrete state (a superset):
// the plant's forward zones, following environment moves always and
// controllable moves only inside their rule zones. Guards need only be exact there.
const Federation& Builder::explored(DiscreteId d) {
  if (explored_.empty()) {
    std::map<DiscreteId, const Plan*> plan_of;
    for (const auto& plan : plans_) plan_of[plan.discrete] = &plan;
    std::vector<std::pair<DiscreteId, DBM>> waiting;
    auto admit = [&](DiscreteId state, DBM zone) {
      auto [it, inserted] = explored_.try_emplace(state, dimension_);
      if (!inserted && Federation(zone).is_subset_of(it->second)) return;
      it->second.add(zone);
      waiting.emplace_back(state, std::move(zone));
    };
    SymbolicState initial = graph_.initial();
    if (!initial.zone.is_empty()) admit(initial.discrete, std::move(initial.zone));
    while (!waiting.empty()) {
      auto [state, zone] = std::move(waiting.back());
      waiting.pop_back();
      const auto& transitions = graph_.transitions(state);
      const auto found = plan_of.find(state);
      for (std::uint32_t k = 0; k < transitions.size(); ++k) {
        const Transition& t = transitions[k];
        Federation from(zone);
        if (t.controllable) {
          Federation allowed(dimension_);
          if (found != plan_of.end())
            for (const auto& r : found->second->rules)
              if (r.transition && *r.transition == k) allowed.add(r.zone);
          from.intersect(allowed);
        }
        for (const DBM& part : from)
          for (const DBM& next : graph_.post(t, part)) admit(t.target, next);
      }
    }
  }
  auto it = explored_.find(d);
  if (it == explored_.end()) it = explored_.try_emplace(d, dimension_).first;
  return it->second;
}

std::string Builder::zone_text(const DBM& zone, DiscreteId d) {
  std::vector<zones::ClockConstraint> kept = zone.minimal_constraints();
  const Federation& context = explored(d);
  const Federation exact(zone);
  for (std::size_t k = kept.size(); k-- > 0;) {
    if (kept[k].i == 0 || kept[k].j == 0) continue;
    std::vector<zones::ClockConstraint> trial = kept;
    trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(k));
    Federation relaxed(DBM::from_constraints(dimension_, trial));
    relaxed.intersect(context);
    if (relaxed.is_subset_of(exact)) kept = std::move(trial);
  }
  // Differences that remain (the strategy separates valuations by one) are
  // kept: exact, but the closed loop is then analysed without extrapolation.
  return zones::to_constraint_string(DBM::from_constraints(dimension_, kept), names_.clock);
}

void Builder::obligation(const std::string& location_id, DiscreteId d, const Federation& points,
                         const Federation& moves) {
  // Checked by the model checker on the reachable points (recheck), not here.
  std::string name;
  for (const auto& l : controller_.locations)
    if (l.id == location_id) name = l.internal_name;
  obligations_.push_back({name, points, moves});
  if (obligation_texts_.size() < 16)
    obligation_texts_.push_back("(" + controller_.name.text + "." + name + " && !" + prefix + "moved && (" +
                                federation_text(points, d) + ") && !(" + federation_text(moves, d) + "))");
}

void Builder::plan_states() {
  std::map<DiscreteId, std::size_t> index;
  auto plan_of = [&](DiscreteId d) -> Plan& {
    auto [it, inserted] = index.try_emplace(d, plans_.size());
    if (inserted) {
      plans_.emplace_back(dimension_);
      plans_.back().discrete = d;
    }
    return plans_[it->second];
  };
  for (const auto& s : strategy_.states) {
    Plan& plan = plan_of(s.discrete);
    for (const auto& r : s.rules) {
      Federation zone(r.zone);
      zone.reduce();
      plan.rules.push_back({r.transition, std::move(zone)});
    }
  }
  if (reachability_) {
    for (const auto& node : result_.nodes)
      if (!node.terminal.is_empty()) plan_of(node.discrete).won.add(node.terminal);
  } else if (objective_.goal) {
    // A[ p W q ]: once q holds the game is won; the controller lets go there.
    for (auto& plan : plans_) {
      Federation region(dimension_);
      for (const auto& r : plan.rules)
        if (!r.transition) region.add(r.zone);
      Federation q = graph_.evaluate(*objective_.goal, plan.discrete);
      q.intersect(region);
      plan.won = std::move(q);
      for (auto& r : plan.rules) r.zone.subtract(plan.won);
    }
  }
  for (auto& plan : plans_) {
    plan.won.reduce();
    for (auto& r : plan.rules) {
      r.zone.reduce();
      plan.domain.add(r.zone);
    }
    plan.domain.add(plan.won);
  }
}

// A state where time may pass: wait pieces with invariants and switches,
// take pieces urgent (reachability), goal pieces to Won.
void Builder::encode_delay_state(const Plan& plan) {
  const std::string test = state_test(plan.discrete);
  const std::string where = graph_.describe_discrete(plan.discrete);
  const Federation after = just_before(plan.domain);  // points whose next instants are in the domain
  int& piece = pieces_;
  for (const auto& rule : plan.rules) {
    const bool wait = !rule.transition.has_value();
    if (!wait && !reachability_) continue;  // permissive moves: plant guards only
    for (const DBM& zone : rule.zone) {
      ++piece;
      const std::string ztext = zone_text(zone, plan.discrete);
      const DBM next = just_before(zone);
      if (wait) {
        // Invariant and switches per upper bound of the piece.
        std::vector<std::string> invariant, strict_closed;
        std::vector<std::pair<std::string, bool>> switches;  // guard, to Decide (else Advance)
        std::vector<std::pair<DBM, Federation>> at_bound;    // (points, allowed moves there)
        for (std::uint32_t i = 1; i < dimension_; ++i) {
          const Bound b = zone.at(i, 0);
          if (b.is_infinite()) continue;
          const std::string& clock = names_.clock[i];
          const std::string c = std::to_string(b.constant());
          if (b.is_strict()) {
            // The points where the delay leaves the piece (x == c) are not in
            // it: wait up to them if they are in the domain, else never reach them.
            DBM facet = closure(zone);
            facet.constrain(i, 0, Bound::weak(b.constant()));
            facet.constrain(0, i, Bound::weak(-b.constant()));
            // Reachability: always wait up to them, so that a hole in the
            // strategy shows as a deadlock of Decide in the recheck.
            if (reachability_ || Federation(facet).is_subset_of(plan.domain)) {
              invariant.push_back(clock + " <= " + c);
              strict_closed.push_back(clock + " < " + c);
              switches.emplace_back(clock + " >= " + c, true);
            } else if (!Federation(facet).intersects(plan.domain)) {
              invariant.push_back(clock + " < " + c);
            } else {
              refuse("in state " + where + " the wait zone (" + ztext +
                     ") ends where the strategy partly has no rule (" + clock + " == " + c + ")");
            }
          } else {
            // x == c is in the piece, the instants after it are not.
            DBM facet(zone);
            facet.constrain(0, i, Bound::weak(-b.constant()));
            invariant.push_back(clock + " <= " + c);
            if (reachability_ || Federation(facet).is_subset_of(after)) {
              switches.emplace_back(clock + " >= " + c, false);
            } else if (Federation(facet).intersects(after)) {
              refuse("in state " + where + " the wait zone (" + ztext +
                     ") ends where the strategy partly has no rule for the next instants (" + clock +
                     " == " + c + ")");
            } else {
              // The plant must move at the bound: some allowed move must be enabled there.
              Federation moves(dimension_);
              for (const auto& r : plan.rules)
                if (r.transition) {
                  Federation m = graph_.enabled(graph_.transitions(plan.discrete)[*r.transition]);
                  m.intersect(r.zone);
                  moves.add(std::move(m));
                }
              // Where the plant's own invariant stops time, the environment is forced: not the controller's
              // doing.
              Federation plant_blocked(facet);
              plant_blocked.subtract(just_before(Federation(graph_.invariant(plan.discrete))));
              moves.add(std::move(plant_blocked));
              at_bound.push_back({facet, std::move(moves)});
            }
          }
        }
        const std::string w = location("W" + std::to_string(piece), false, false, join(invariant, " && "),
                                       "state " + where + ": wait while " + ztext);
        edge(decide_, w, conjunction({test, ztext}), "", std::string(prefix) + "moved = false");
        if (!next.is_empty()) edge(advance_, w, conjunction({test, zone_text(next, plan.discrete)}), "", "");
        for (const auto& [guard, to_decide] : switches) {
          std::string not_moved = "!";
          not_moved += prefix;
          not_moved += "moved";
          std::vector<std::string> parts{not_moved, guard};
          if (!to_decide)
            for (const auto& s : strict_closed) parts.push_back(s);
          edge(w, to_decide ? decide_ : advance_, conjunction(parts), "", "");
        }
        edge(w, decide_, std::string(prefix) + "moved", std::string(prefix) + "resync!", "");
        for (const auto& [points, moves] : at_bound) obligation(w, plan.discrete, Federation(points), moves);
      } else {
        const std::string t = location("T" + std::to_string(piece), false, true, "",
                                       "state " + where + ": take the move now, in " + ztext);
        edge(decide_, t, conjunction({test, ztext}), "", std::string(prefix) + "moved = false");
        edge(t, decide_, std::string(prefix) + "moved", std::string(prefix) + "resync!", "");
        const Federation enabled = graph_.enabled(graph_.transitions(plan.discrete)[*rule.transition]);
        obligation(t, plan.discrete, Federation(zone), enabled);
        if (!next.is_empty()) {
          // Reached by a delay at the piece's open lower end: take it in the
          // piece (its upper bounds as they are), within one time unit if unbounded.
          std::vector<std::string> invariant;
          for (std::uint32_t i = 1; i < dimension_; ++i) {
            const Bound b = zone.at(i, 0);
            if (b.is_infinite()) continue;
            invariant.push_back(names_.clock[i] + (b.is_strict() ? " < " : " <= ") +
                                std::to_string(b.constant()));
          }
          if (invariant.empty()) {
            invariant.push_back("z <= 1");
            uses_soon_clock_ = true;
          }
          const std::string s = location("S" + std::to_string(piece), false, false, join(invariant, " && "),
                                         "state " + where + ": take the move soon, in " + ztext);
          edge(advance_, s, conjunction({test, zone_text(next, plan.discrete)}), "",
               invariant.back() == "z <= 1" ? "z = 0" : "");
          edge(s, decide_, std::string(prefix) + "moved", std::string(prefix) + "resync!", "");
          obligation(s, plan.discrete, Federation(zone), enabled);
        }
      }
    }
  }
  for (const DBM& zone : plan.won) {
    edge(decide_, won_, conjunction({test, zone_text(zone, plan.discrete)}), "",
         std::string(prefix) + "moved = false");
    const DBM next = just_before(zone);
    if (!next.is_empty()) edge(advance_, won_, conjunction({test, zone_text(next, plan.discrete)}), "", "");
  }
}

// A state where time cannot pass (urgent or committed locations, urgent
// channels): the plant's guards decide; the controller only follows.
void Builder::encode_instant_state(const Plan& plan) {
  const std::string test = state_test(plan.discrete);
  if (passive_.empty()) {
    passive_ =
        location("Passive", false, false, "", "a state where time cannot pass: the plant's guards decide");
    edge(passive_, decide_, std::string(prefix) + "moved", std::string(prefix) + "resync!", "");
  }
  for (const auto& rule : plan.rules)
    for (const DBM& zone : rule.zone)
      edge(decide_, passive_, conjunction({test, zone_text(zone, plan.discrete)}), "",
           std::string(prefix) + "moved = false");
  for (const DBM& zone : plan.won)
    edge(decide_, won_, conjunction({test, zone_text(zone, plan.discrete)}), "",
         std::string(prefix) + "moved = false");
}

void Builder::classify_edges() {
  std::set<DiscreteId> seen;
  for (const auto& node : result_.nodes) {
    if (!seen.insert(node.discrete).second) continue;
    for (const auto& t : graph_.transitions(node.discrete)) {
      if (t.controllable) continue;
      for (const auto& e : t.edges) {
        const auto& edge =
            system_.processes[static_cast<std::size_t>(e.process)].edges[static_cast<std::size_t>(e.edge)];
        if (edge.controllable) {
          free_.insert({e.process, e.edge});
          free_controllable_ = true;
        }
      }
    }
  }
}

bool restricted(const std::set<std::pair<std::int32_t, std::int32_t>>& free,
                const lang::CheckedSystem& system, const EdgeInstance& e) {
  const auto& edge =
      system.processes[static_cast<std::size_t>(e.process)].edges[static_cast<std::size_t>(e.edge)];
  return edge.controllable && !free.count({e.process, e.edge});
}

// With controllable edges that cannot be restricted (they also take part in
// environment moves), a controllable move might fire through the guarded
// copies of its other edges where the strategy does not allow it: refused.
void Builder::check_restriction_exact(const Plan& plan) {
  const auto& transitions = graph_.transitions(plan.discrete);
  for (std::uint32_t k = 0; k < transitions.size(); ++k) {
    const Transition& t = transitions[k];
    if (!t.controllable) continue;
    Federation possible = graph_.enabled(t);
    for (const auto& e : t.edges) {
      if (!restricted(free_, system_, e)) continue;
      Federation allowed(dimension_);
      for (const auto& r : plan.rules) {
        if (!r.transition) continue;
        const Transition& other = transitions[*r.transition];
        if (!other.controllable) continue;
        if (std::find(other.edges.begin(), other.edges.end(), e) != other.edges.end()) allowed.add(r.zone);
      }
      possible.intersect(allowed);
    }
    Federation permitted(dimension_);
    for (const auto& r : plan.rules)
      if (r.transition && *r.transition == k) permitted.add(r.zone);
    if (!possible.is_subset_of(permitted))
      refuse("in state " + graph_.describe_discrete(plan.discrete) + " the move " +
             graph_.describe_transition(t) +
             " could not be prevented where the strategy does not take it: its edges also take part in "
             "environment moves");
  }
}

void Builder::copy_controllable_moves(const Plan& plan) {
  const std::string test = state_test(plan.discrete);
  const auto& transitions = graph_.transitions(plan.discrete);
  for (const auto& rule : plan.rules) {
    if (!rule.transition) continue;
    const Transition& t = transitions[*rule.transition];
    if (!t.controllable) continue;  // a forced environment move: nothing to allow
    for (const auto& instance : t.edges) {
      if (!restricted(free_, system_, instance)) continue;
      const auto& process = system_.processes[static_cast<std::size_t>(instance.process)];
      const auto& checked = process.edges[static_cast<std::size_t>(instance.edge)];
      const auto& tmpl = system_.network->templates[static_cast<std::size_t>(process.template_index)];
      const models::Edge& original = tmpl.edges[static_cast<std::size_t>(checked.document_index)];
      for (const DBM& zone : rule.zone) {
        models::Edge copy = original;
        std::vector<std::string> parts;
        if (!blank(original.guard.text)) parts.push_back("(" + trimmed(original.guard.text) + ")");
        parts.push_back(std::string(prefix) + "pid == " + std::to_string(instance.process));
        for (const auto& s : checked.selections)
          parts.push_back(s.name +
                          " == " + std::to_string(instance.bindings[static_cast<std::size_t>(s.binding)]));
        parts.push_back(test);
        parts.push_back(zone_text(zone, plan.discrete));
        copy.guard.text = conjunction(parts);
        copy.guard.modified = true;
        copy.id.clear();
        copy.comments.text = "gotiga controller: allowed in state " +
                             graph_.describe_discrete(plan.discrete) + " when " +
                             zone_text(zone, plan.discrete);
        copies_by_edge_[{process.template_index, checked.document_index}].push_back(std::move(copy));
        ++copies_;
      }
    }
  }
}

ClosedLoop Builder::build() {
  if (strategy_.player != Strategy::Player::controller || !result_.winning)
    throw ControllerRefused("no controller to export: the controller cannot win this game");
  if (strategy_.kind != objective_.kind)
    throw ControllerRefused("the strategy was computed for another objective");
  reachability_ = objective_.kind == ObjectiveKind::reachability;
  const models::Network& plant = *system_.network;
  if (network_uses_prefix(plant))
    refuse(std::string("the plant already uses names containing '") + prefix + "'");
  PlantInstrumentation instrumentation = instrument_plant(system_);
  names_ = instrumentation.names;
  names_.clock[0] = "0";

  std::string controller_name = options_.controller_name;
  {
    bool clash = plant.find_template(controller_name) != nullptr || system_.find_process(controller_name);
    if (clash || controller_name.empty()) controller_name = std::string(prefix) + "Controller";
  }

  plan_states();
  classify_edges();

  controller_.name.text = controller_name;
  decide_ = location("Decide", true, false, "", "reads the plant's state and picks the strategy's rule");
  advance_ =
      location("Advance", true, false, "", "at the end of a wait zone: picks the rule of the next instants");
  won_ = location("Won", false, false, "", "the objective is decided: the controller lets go");
  controller_.initial = decide_;

  for (const auto& plan : plans_) {
    if (graph_.delay_allowed(plan.discrete))
      encode_delay_state(plan);
    else
      encode_instant_state(plan);
    if (free_controllable_) check_restriction_exact(plan);
    copy_controllable_moves(plan);
  }
  if (uses_soon_clock_) controller_.declarations.text = "clock z;  // time spent in a 'take soon' location\n";

  ClosedLoop loop;
  loop.network = plant;
  models::Network& net = loop.network;
  // Plant edges: environment edges kept (with the instrumentation), controllable
  // ones replaced by their guarded copies.
  std::map<std::int32_t, std::vector<std::size_t>> members;
  for (std::size_t p = 0; p < system_.processes.size(); ++p)
    members[system_.processes[p].template_index].push_back(p);
  for (const auto& [t, processes] : members) {
    auto& tmpl = net.templates[static_cast<std::size_t>(t)];
    const auto& appended = instrumentation.edges.at(t);
    std::map<std::int32_t, std::int32_t> checked_index;  // document edge -> index in Process::edges
    const auto& first = system_.processes[processes.front()];
    for (std::size_t e = 0; e < first.edges.size(); ++e)
      checked_index[first.edges[e].document_index] = static_cast<std::int32_t>(e);
    std::vector<models::Edge> edges;
    auto instrument = [&](models::Edge& e, std::size_t k) {
      const std::string own = trimmed(e.assignment.text);
      e.assignment.text = (own.empty() ? std::string() : own + ", ") + appended[k].appended_update;
      e.assignment.modified = true;
    };
    for (std::size_t k = 0; k < tmpl.edges.size(); ++k) {
      auto it = checked_index.find(static_cast<std::int32_t>(k));
      if (it == checked_index.end())
        refuse("edge " + std::to_string(k + 1) + " of template " + tmpl.name.text + " is not analysed");
      const auto& checked = first.edges[static_cast<std::size_t>(it->second)];
      std::vector<std::string> kept_for;
      bool all = true;
      for (auto p : processes) {
        const bool keep = !checked.controllable || free_.count({static_cast<std::int32_t>(p), it->second});
        if (keep)
          kept_for.push_back(std::string(prefix) + "pid == " + std::to_string(p));
        else
          all = false;
      }
      if (!kept_for.empty()) {
        models::Edge e = tmpl.edges[k];
        if (!all) {
          const std::string own = trimmed(e.guard.text);
          e.guard.text =
              (own.empty() ? std::string() : "(" + own + ") && ") + "(" + join(kept_for, " || ") + ")";
          e.guard.modified = true;
        }
        instrument(e, k);
        edges.push_back(std::move(e));
      }
      auto copies = copies_by_edge_.find({t, static_cast<std::int32_t>(k)});
      if (copies != copies_by_edge_.end())
        for (auto& copy : copies->second) {
          instrument(copy, k);
          edges.push_back(std::move(copy));
        }
    }
    tmpl.edges = std::move(edges);
  }
  rewrite_system(net, system_, instrumentation.instantiated, controller_name);
  net.declarations.text += instrumentation.globals;
  net.declarations.modified = true;
  net.templates.push_back(controller_);

  // The recheck queries.
  const std::string stay_text = objective_.stay ? predicate_text(objective_, false) : "";
  const std::string goal_text = objective_.goal ? predicate_text(objective_, true) : "";
  const std::string p = stay_text.empty() ? "" : "(" + stay_text + ")";
  const std::string q = goal_text.empty() ? "" : "(" + goal_text + ")";
  const std::string won = controller_name + ".Won";
  using Method = RecheckQuery::Method;
  const std::string stay_query = "A[] " + p + " || " + q + " || " + won;
  const std::string domain_query =
      "A[] not ((" + controller_name + ".Decide || " + controller_name + ".Advance) && deadlock)";
  if (reachability_) {
    loop.queries.push_back({"A<> " + q, "every run of the closed loop reaches the goal"});
    if (!p.empty())
      loop.queries.push_back(
          {stay_query, "the stay condition holds until the goal", Method::before_goal, true, false});
  } else if (q.empty()) {
    loop.queries.push_back({"A[] " + p, "every state of the closed loop satisfies the safety condition"});
    loop.queries.push_back({domain_query,
                            "the closed loop never leaves the states and zones the strategy covers",
                            Method::before_goal, false, true});
  } else {
    loop.queries.push_back({stay_query, "the safety condition holds until the release condition (or forever)",
                            Method::before_goal, true, false});
    loop.queries.push_back({domain_query,
                            "the closed loop stays where the strategy has rules until the release condition",
                            Method::before_goal, false, true});
  }
  if (!obligations_.empty()) {
    // Checked by a search of the closed loop (as a query the negated unions
    // can grow exponentially); the query form is written for the first few.
    RecheckQuery query{"A[] not (" + join(obligation_texts_, " || ") + ")",
                       "wherever the controller stops time, a move of the strategy is enabled",
                       Method::before_goal, false, false};
    query.obligations = true;
    if (obligation_texts_.size() < obligations_.size()) query.formula = "// too long to write as a query";
    loop.queries.push_back(std::move(query));
  }
  loop.obligations = obligations_;
  loop.clock_names = names_.clock;
  loop.stay = stay_text;
  loop.goal = goal_text;
  net.queries.clear();
  net.had_queries_element = true;
  for (const auto& rq : loop.queries) {
    if (rq.formula.rfind("//", 0) == 0) continue;
    models::Query query;
    query.formula.text = rq.formula;
    query.comment.text = rq.meaning + " (gotiga --recheck, for " + objective_.text + ")";
    net.queries.push_back(std::move(query));
  }

  loop.controller = controller_name;
  loop.kind = objective_.kind;
  loop.objective = objective_.text;
  loop.controller_locations = controller_.locations.size();
  loop.controller_edges = edge_count_;
  loop.plant_edge_copies = copies_;
  loop.strategy_states = strategy_.states.size();

  // The closed loop must be a valid model: anything the instrumentation did
  // not foresee is refused here rather than exported.
  models::Diagnostics diagnostics;
  lang::CheckedSystem checked = lang::check_network(net, diagnostics);
  if (diagnostics.has_errors()) {
    std::string first;
    for (const auto& d : diagnostics.all())
      if (d.severity == models::Severity::error) {
        first = d.format();
        break;
      }
    refuse("the closed loop does not type-check: " + first);
  }
  if (checked.processes.size() != system_.processes.size() + 1) refuse("the closed loop has other processes");
  for (std::size_t k = 0; k < system_.processes.size(); ++k)
    if (checked.processes[k].name != system_.processes[k].name)
      refuse("process " + system_.processes[k].name + " is numbered differently in the closed loop");
  return loop;
}

}  // namespace

ClosedLoop build_controller(ZoneGraph& graph, const GameResult& result, const Strategy& strategy,
                            const Objective& objective, const ControllerOptions& options) {
  Builder builder(graph, result, strategy, objective, options);
  return builder.build();
}

}  // namespace gotiga::solver::game
