// The closed loop plant ∥ Controller for a won game (docs/controller.md).

#include "gotiga/solver/game/controller.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "checked_closed_loop.hpp"
#include "controller_plant.hpp"
#include "game/game_node.hpp"
#include "gotiga/models/text.hpp"

namespace gotiga::solver::game {

using namespace controller_detail;

namespace {

namespace lang = models::language;
using zones::Bound;
using zones::DBM;
using zones::Federation;

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r\n") == std::string::npos;
}

// The objective's predicates as text: from the formula where it is one
// predicate, otherwise from the compiled constraint's source text.
std::string predicate_text(const Objective& objective, bool goal) {
  const std::string& f = objective.text;
  if (goal && !objective.stay) {
    const auto at = f.find("A<>");
    if (at != std::string::npos) return models::trimmed(f.substr(at + 3));
  }
  if (!goal && !objective.goal) {
    const auto at = f.find("A[]");
    if (at != std::string::npos) return models::trimmed(f.substr(at + 3));
  }
  const auto* c = goal ? objective.goal : objective.stay;
  return c ? models::trimmed(c->text) : std::string();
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

  CheckedClosedLoop build();

 private:
  std::string state_test(DiscreteId d) const;
  // "(Robot.AT_OUTPUT, Camera.ON) where <test>": the locations and the test, for comments.
  std::string brief_state(DiscreteId d) const;
  std::int32_t slot_value(DiscreteId d, std::size_t slot) const;
  std::string slot_test(std::size_t slot, std::int32_t value) const;
  void compute_state_tests(const std::set<DiscreteId>& quiet);
  // The zone as a guard over the names visible everywhere. Constraints that
  // every reachable valuation of the state satisfies anyway (they hold on the
  // explored zones) are left out, differences first: guards are evaluated
  // only where the closed loop can be.
  std::string zone_text(const DBM& zone, DiscreteId d);
  std::string federation_text(const Federation& federation, DiscreteId d) {
    if (federation.is_empty()) return "false";
    std::vector<std::string> parts;
    for (const DBM& z : federation) {
      const std::string t = zone_text(z, d);
      if (t == "true") return "true";
      parts.push_back("(" + t + ")");
    }
    return models::join(parts, " || ");
  }
  const Federation& explored(DiscreteId d);
  bool reachable(const DBM& zone, DiscreteId d) { return explored(d).intersects(zone); }
  std::string conjunction(std::vector<std::string> parts) const {
    std::vector<std::string> kept;
    for (auto& p : parts)
      if (!p.empty() && p != "true") kept.push_back(std::move(p));
    return kept.empty() ? std::string() : models::join(kept, " && ");
  }
  std::string location(const std::string& name, bool committed, bool urgent, const std::string& invariant,
                       const std::string& comment);
  void edge(const std::string& source, const std::string& target, const std::string& guard,
            const std::string& sync, const std::string& update);
  // The edge back to Decide after a plant move (urgent), except while the
  // plant is in a quiet state (quiet_tests_).
  void resync(const std::string& source);
  void plan_states();
  void take_at_open_starts();
  void encode_delay_state(const Plan& plan);
  void encode_instant_state(const Plan& plan);
  // Where the controller stops time (urgent take location, bound of a wait
  // zone) it relies on a move: "at `points` of `location`, one of `moves` is
  // enabled" becomes part of a recheck query.
  void obligation(const std::string& location_id, DiscreteId d, const Federation& points,
                  const Federation& moves, const std::string& strict_bound = "");
  void classify_edges();
  void check_restriction_exact(const Plan& plan);
  void copy_controllable_moves(const Plan& plan);
  std::string process_of(std::int32_t p) const { return system_.processes[static_cast<std::size_t>(p)].name; }

  ZoneGraph& graph_;
  const GameResult& result_;
  const Strategy& strategy_;
  const Objective& objective_;
  const ControllerOptions& options_;
  std::vector<std::string> strict_used_;  // "location: x < c"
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
  std::map<DiscreteId, std::string> state_tests_;  // the reached states' tests
  // Tests of groups of quiet states: time cannot pass there and no goal
  // point is reached, so the controller has nothing to do (it stays where it
  // is after a plant move into one, or goes to Passive from Decide).
  std::vector<std::string> quiet_tests_;
  std::map<DiscreteId, std::vector<std::pair<DBM, std::string>>> zone_texts_;  // zone_text's results
  // (process, edge) of controllable edges that also take part in environment moves: never restricted.
  std::set<std::pair<std::int32_t, std::int32_t>> free_;
  bool free_controllable_ = false;
  // Guarded copies per (template, document edge).
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<models::Edge>> copies_by_edge_;
};

std::string Builder::state_test(DiscreteId d) const {
  auto it = state_tests_.find(d);
  if (it == state_tests_.end()) refuse("a strategy state the closed loop cannot reach was encoded");
  return it->second;
}

std::string Builder::brief_state(DiscreteId d) const {
  std::string s = "(";
  const auto locations = graph_.store().locations(d);
  for (std::size_t p = 0; p < locations.size(); ++p) {
    const auto& process = system_.processes[p];
    s +=
        (p ? ", " : "") + process.name + "." + process.locations[static_cast<std::size_t>(locations[p])].name;
  }
  s += ")";
  const std::string test = state_test(d);
  return test.empty() ? s : s + " where " + test;
}

// The value of a slot (process location, then variable) in a discrete state, and its test as text.
std::int32_t Builder::slot_value(DiscreteId d, std::size_t slot) const {
  const std::size_t processes = system_.processes.size();
  if (slot < processes) return graph_.store().locations(d)[slot];
  return graph_.store().variables(d)[slot - processes];
}

std::string Builder::slot_test(std::size_t slot, std::int32_t value) const {
  const std::size_t processes = system_.processes.size();
  if (slot < processes) return names_.location[slot] + " == " + std::to_string(value);
  const auto& variable = system_.variables[slot - processes];
  const std::string& name = names_.variable[slot - processes];
  if (variable.is_bool && variable.process < 0) return value ? name : "!" + name;
  return name + " == " + std::to_string(value);
}

// A test per discrete state the closed loop can reach (explored) that holds
// there and in no other of them: the path to the state in a decision tree
// over the locations and variables. States outside this set are never
// reached, so the tests need not exclude them (docs/controller.md); testing
// every location and variable instead would make the closed loop's text grow
// with the product of the state count and the number of variables.
//
// `quiet`: the quiet states (quiet_tests_). A subtree whose states all are
// quiet gets one test. The split at each node
// is chosen to make subtrees pure first, then to leave the largest group
// smallest.
void Builder::compute_state_tests(const std::set<DiscreteId>& quiet) {
  std::vector<DiscreteId> reached;
  for (const auto& [d, zone] : explored_)
    if (!zone.is_empty()) reached.push_back(d);
  const std::size_t slots = system_.processes.size() + system_.variables.size();
  std::vector<std::string> path;
  std::vector<std::pair<std::int32_t, DiscreteId>> keyed;
  struct Score {
    std::size_t mixed, largest, groups;
    bool better_than(const Score& o) const {
      if (mixed != o.mixed) return mixed < o.mixed;
      if (largest != o.largest) return largest < o.largest;
      return groups > o.groups;
    }
  };
  auto split = [&](auto& self, std::vector<DiscreteId> states, bool inside_quiet) -> void {
    const bool pure =
        std::all_of(states.begin(), states.end(), [&](DiscreteId d) { return quiet.count(d) > 0; });
    if (pure && !inside_quiet) quiet_tests_.push_back(models::join(path, " && "));
    if (states.size() == 1) {
      state_tests_[states.front()] = models::join(path, " && ");
      return;
    }
    std::size_t best = slots;
    Score best_score{states.size() + 1, 0, 0};
    for (std::size_t slot = 0; slot < slots; ++slot) {
      keyed.clear();
      for (DiscreteId d : states) keyed.emplace_back(slot_value(d, slot), d);
      std::sort(keyed.begin(), keyed.end());
      Score score{0, 0, 0};
      for (std::size_t k = 0; k < keyed.size();) {
        std::size_t e = k, quiet_members = 0;
        for (; e < keyed.size() && keyed[e].first == keyed[k].first; ++e)
          quiet_members += quiet.count(keyed[e].second);
        score.mixed += quiet_members != 0 && quiet_members != e - k;
        score.largest = std::max(score.largest, e - k);
        ++score.groups;
        k = e;
      }
      if (score.groups > 1 && score.better_than(best_score)) {
        best = slot;
        best_score = score;
      }
    }
    if (best == slots) refuse("two discrete states of the plant cannot be told apart by its variables");
    std::map<std::int32_t, std::vector<DiscreteId>> groups;
    for (DiscreteId d : states) groups[slot_value(d, best)].push_back(d);
    for (auto& [value, group] : groups) {
      path.push_back(slot_test(best, value));
      self(self, std::move(group), inside_quiet || pure);
      path.pop_back();
    }
  };
  if (!reached.empty()) split(split, std::move(reached), false);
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

void Builder::resync(const std::string& source) {
  std::vector<std::string> quiet;
  for (const auto& test : quiet_tests_) quiet.push_back("(" + (test.empty() ? "true" : test) + ")");
  std::string guard = std::string(prefix) + "moved";
  if (!quiet.empty()) guard += " && !(" + models::join(quiet, " || ") + ")";
  edge(source, decide_, guard, std::string(prefix) + "resync!", "");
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
// the plant's zones after each step, following environment moves always and
// controllable moves only inside their rule zones, and delays only as far as
// the controller lets time pass: within the (closed) pieces of the
// strategy's domain, and freely once the objective is decided (Won). Guards
// need only be exact there.
const Federation& Builder::explored(DiscreteId d) {
  if (explored_.empty()) {
    std::map<DiscreteId, const Plan*> plan_of;
    for (const auto& plan : plans_) plan_of[plan.discrete] = &plan;
    std::map<DiscreteId, Federation> released;  // after Won
    struct Item {
      DiscreteId state;
      DBM zone;  // delay-closed as far as the controller allows
      bool won;
    };
    std::vector<Item> waiting;
    std::vector<DBM> parts;
    auto admit = [&](DiscreteId state, DBM zone, bool won) {
      auto& seen = won ? released.try_emplace(state, dimension_).first->second
                       : explored_.try_emplace(state, dimension_).first->second;
      if (Federation(zone).is_subset_of(seen)) return;
      seen.add(zone);
      if (won) explored_.try_emplace(state, dimension_).first->second.add(zone);
      waiting.push_back({state, std::move(zone), won});
    };
    // A zone just after a step into `state` (or the initial valuation).
    auto enter = [&](DiscreteId state, DBM zone, bool won) {
      if (zone.is_empty()) return;
      const bool delay = graph_.delay_allowed(state);
      if (won) {
        parts.clear();
        graph_.close_forward(state, std::move(zone), parts);
        for (DBM& p : parts) admit(state, std::move(p), true);
        return;
      }
      const auto found = plan_of.find(state);
      Federation reached(zone);
      if (delay && found != plan_of.end()) {
        const Plan& plan = *found->second;
        Federation later(zone);
        later.up();
        later.intersect(graph_.invariant(state));
        Federation allowed(dimension_);
        for (const DBM& piece : plan.domain) allowed.add(closure(piece));
        later.intersect(allowed);
        reached.add(later);
        Federation decided(reached);
        decided.intersect(plan.won);
        for (const DBM& w : decided) {
          parts.clear();
          graph_.close_forward(state, w, parts);
          for (DBM& p : parts) admit(state, std::move(p), true);
        }
      }
      for (const DBM& z : reached) {
        parts.clear();
        graph_.extrapolate(state, z, parts);
        for (DBM& p : parts) admit(state, std::move(p), false);
      }
    };
    {
      const DiscreteId initial = graph_.initial_discrete();
      DBM zero = DBM::zero(dimension_);
      if (zero.intersect(graph_.invariant(initial))) enter(initial, std::move(zero), false);
    }
    while (!waiting.empty()) {
      Item item = std::move(waiting.back());
      waiting.pop_back();
      const auto& transitions = graph_.transitions(item.state);
      const auto found = plan_of.find(item.state);
      for (std::uint32_t k = 0; k < transitions.size(); ++k) {
        const Transition& t = transitions[k];
        Federation from(item.zone);
        if (t.controllable) {
          Federation allowed(dimension_);
          if (found != plan_of.end())
            for (const auto& r : found->second->rules)
              if (r.transition && *r.transition == k) allowed.add(r.zone);
          from.intersect(allowed);
        }
        for (const DBM& part : from)
          for (const DBM& next : graph_.post(t, part, false)) enter(t.target, next, item.won);
      }
    }
  }
  auto it = explored_.find(d);
  if (it == explored_.end()) it = explored_.try_emplace(d, dimension_).first;
  return it->second;
}

std::string Builder::zone_text(const DBM& zone, DiscreteId d) {
  auto& known = zone_texts_[d];
  for (const auto& [z, text] : known)
    if (z == zone) return text;
  std::vector<zones::ClockConstraint> kept = zone.minimal_constraints();
  const Federation& context = explored(d);
  const Federation exact(zone);
  // Differences first: a guard with one makes the checker split zones by it.
  for (const bool differences : {true, false})
    for (std::size_t k = kept.size(); k-- > 0;) {
      if ((kept[k].i != 0 && kept[k].j != 0) != differences) continue;
      std::vector<zones::ClockConstraint> trial = kept;
      trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(k));
      Federation relaxed(DBM::from_constraints(dimension_, trial));
      relaxed.intersect(context);
      if (relaxed.is_subset_of(exact)) kept = std::move(trial);
    }
  std::string text = zones::to_constraint_string(DBM::from_constraints(dimension_, kept), names_.clock);
  known.emplace_back(zone, text);
  return text;
}

void Builder::obligation(const std::string& location_id, DiscreteId d, const Federation& points,
                         const Federation& moves, const std::string& strict_bound) {
  // Checked by the model checker on the reachable points (recheck), not here.
  std::string name;
  for (const auto& l : controller_.locations)
    if (l.id == location_id) name = l.internal_name;
  obligations_.push_back({name, points, moves, !strict_bound.empty(), strict_bound});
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
    for (const auto& node : nodes_of(result_))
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
  if (reachability_ && options_.take_at_open_starts) take_at_open_starts();
}

// A take piece entered by a delay at its open lower end, whose move must
// happen before a strict upper bound where the strategy has no rule, needs
// an action inside an open time interval, which no automaton without strict
// invariants can force (docs/controller.md). Where the move is enabled at
// the piece's lower end itself (the last points of the wait piece before
// it) and leads into the strategy's domain, the controller takes it there:
// those points move from the wait rule to the take rule.
void Builder::take_at_open_starts() {
  std::map<DiscreteId, const Plan*> plan_of;
  for (const auto& plan : plans_) plan_of[plan.discrete] = &plan;
  for (auto& plan : plans_) {
    if (!graph_.delay_allowed(plan.discrete)) continue;
    auto wait =
        std::find_if(plan.rules.begin(), plan.rules.end(), [](const Rule& r) { return !r.transition; });
    if (wait == plan.rules.end()) continue;
    const auto& transitions = graph_.transitions(plan.discrete);
    for (auto& rule : plan.rules) {
      if (!rule.transition) continue;
      const Transition& t = transitions[*rule.transition];
      const auto target = plan_of.find(t.target);
      if (target == plan_of.end()) continue;
      Federation moved(dimension_);
      for (const DBM& zone : rule.zone) {
        bool open_deadline = false;
        for (std::uint32_t i = 1; i < dimension_ && !open_deadline; ++i) {
          const Bound b = zone.at(i, 0);
          if (b.is_infinite() || !b.is_strict()) continue;
          DBM facet = closure(zone);
          facet.constrain(i, 0, Bound::weak(b.constant()));
          facet.constrain(0, i, Bound::weak(-b.constant()));
          open_deadline = !Federation(facet).is_subset_of(plan.domain);
        }
        if (!open_deadline) continue;
        Federation start(just_before(zone));
        start.intersect(wait->zone);
        start.intersect(graph_.enabled(t));
        for (const DBM& point : start) {
          bool covered = true;
          for (const DBM& next : graph_.post(t, point, false))
            covered = covered && Federation(next).is_subset_of(target->second->domain);
          if (covered) moved.add(point);
        }
      }
      if (moved.is_empty()) continue;
      wait->zone.subtract(moved);
      wait->zone.reduce();
      rule.zone.add(moved);
      rule.zone.reduce();
    }
  }
}

// A state where time may pass: wait pieces with invariants and switches,
// take pieces urgent (reachability), goal pieces to Won. No invariant is
// strict (UPPAAL warns about strict invariants, and UPPAAL-TIGA refuses them):
// where a piece's strict upper bound x < c would have to stop time before c,
// the points x == c either belong to the strategy's domain (the controller
// switches there) or the export is refused (docs/controller.md).
void Builder::encode_delay_state(const Plan& plan) {
  const std::string test = state_test(plan.discrete);
  const std::string where = graph_.describe_discrete(plan.discrete);
  const std::string brief = brief_state(plan.discrete);  // for comments
  const Federation after = just_before(plan.domain);     // points whose next instants are in the domain
  const Federation& context = explored(plan.discrete);
  const std::string not_moved = "!" + std::string(prefix) + "moved";

  // The moves the strategy allows, where they are enabled (a plant that must
  // move at a wait bound must be able to take one of them there).
  Federation moves(dimension_);
  for (const auto& r : plan.rules)
    if (r.transition) {
      Federation m = graph_.enabled(graph_.transitions(plan.discrete)[*r.transition]);
      m.intersect(r.zone);
      moves.add(std::move(m));
    }
  // Where the plant's own invariant stops time, the environment is forced: not the controller's doing.
  const Federation plant_open = just_before(Federation(graph_.invariant(plan.discrete)));

  // A piece's single-clock upper bounds: invariant (never strict), switches
  // at the bounds (to Advance for a weak bound, where the next instants
  // belong to another piece; to Decide for a strict one, where the bound
  // point itself does), and obligations where the plant must move.
  struct Bounds {
    std::vector<std::string> invariant;
    std::vector<std::pair<std::string, bool>> switches;           // guard, to Decide (else Advance)
    std::vector<std::pair<Federation, Federation>> owed;          // (points, moves allowed there)
    std::vector<std::pair<Federation, std::string>> unreachable;  // (points, the strict bound they are on)
    std::vector<std::string> strict;                              // strict invariants (when allowed)
    Federation advance_points;                                    // where this piece enters Advance
  };
  // `entry`: for a take piece entered by a delay, the points it is entered at.
  auto bounds_of = [&](const DBM& zone, bool waits, const Federation* entry = nullptr) {
    Bounds out{{}, {}, {}, {}, {}, Federation(dimension_)};
    std::vector<std::string> strict_closed;  // the piece's strict bounds, for switches at its weak ones
    for (std::uint32_t i = 1; i < dimension_; ++i) {
      const Bound b = zone.at(i, 0);
      if (!b.is_infinite() && b.is_strict())
        strict_closed.push_back(names_.clock[i] + " < " + std::to_string(b.constant()));
    }
    for (std::uint32_t i = 1; i < dimension_; ++i) {
      const Bound b = zone.at(i, 0);
      if (b.is_infinite()) continue;
      const std::string& clock = names_.clock[i];
      const std::string c = std::to_string(b.constant());
      if (entry && b.is_strict() && b.constant() >= 1) {
        // A take piece entered where x < c - 1 passes x == c - 1 before its
        // strict bound: the move is taken by then, at a closed point.
        DBM late = DBM::universal(dimension_);
        late.constrain(0, i, Bound::weak(-(b.constant() - 1)));
        if (!entry->intersects(late)) {
          out.invariant.push_back(clock + " <= " + std::to_string(b.constant() - 1));
          continue;
        }
      }
      out.invariant.push_back(clock + " <= " + c);
      // The points where the delay reaches the bound.
      DBM facet = b.is_strict() ? closure(zone) : zone;
      facet.constrain(i, 0, Bound::weak(b.constant()));
      facet.constrain(0, i, Bound::weak(-b.constant()));
      Federation at(facet);
      at.intersect(context);
      if (at.is_empty()) continue;
      if (b.is_strict()) {
        // x == c is outside the piece: the controller switches to Decide
        // there, and the strategy's rule for those points takes over. A
        // reachability wait piece always does, so that a hole in the strategy
        // shows as a deadlock of Decide in the recheck.
        Federation outside(at);
        outside.subtract(plan.domain);
        const bool deadline = !waits && options_.strict_take_deadlines && options_.strict_invariants;
        if ((reachability_ && waits) || (outside.is_empty() && !deadline)) {
          out.switches.emplace_back(clock + " >= " + c, true);
          continue;
        }
        // Where the strategy has no rule at x == c, it must be left before:
        // only a strict invariant could force that. The invariant stays
        // x <= c, and the recheck requires that the closed loop never gets
        // there (docs/controller.md); or, when strict invariants are allowed,
        // it is x < c.
        Federation inside(at);
        inside.intersect(plan.domain);
        for (const DBM& part : inside)
          out.switches.emplace_back(conjunction({clock + " >= " + c, zone_text(part, plan.discrete)}), true);
        if (options_.strict_invariants) {
          out.invariant.back() = clock + " < " + c;
          out.strict.push_back(clock + " < " + c);
        } else {
          out.unreachable.emplace_back(outside, clock + " < " + c);
        }
        continue;
      }
      // x == c is in the piece; the instants after it are not.
      Federation onward(at), stop(at);
      onward.intersect(after);
      stop.subtract(after);
      if (reachability_ || stop.is_empty()) {
        std::vector<std::string> parts{clock + " >= " + c};
        parts.insert(parts.end(), strict_closed.begin(), strict_closed.end());
        out.switches.emplace_back(conjunction(parts), false);
        out.advance_points.add(at);
        continue;
      }
      // Where the next instants have no rule, the plant must move at the
      // bound (the invariant stops time); where they have one, Advance takes over.
      for (const DBM& part : onward) {
        std::vector<std::string> parts{clock + " >= " + c};
        parts.insert(parts.end(), strict_closed.begin(), strict_closed.end());
        parts.push_back(zone_text(part, plan.discrete));
        out.switches.emplace_back(conjunction(parts), false);
        out.advance_points.add(part);
      }
      Federation allowed(moves);
      Federation blocked(stop);
      blocked.subtract(plant_open);
      allowed.add(blocked);
      out.owed.emplace_back(stop, std::move(allowed));
    }
    return out;
  };

  // The pieces: wait pieces, and take pieces (the move now, or soon when
  // entered by a delay at an open lower end). For safety, a wait piece that
  // would have to be left before a strict bound where the strategy has no
  // rule is split: where an allowed move is enabled the controller takes one
  // at once (a closed point, unlike "just before the bound"), and it waits in
  // the rest (docs/controller.md).
  struct Piece {
    DBM zone;
    Bounds bounds;
  };
  struct Take {
    DBM zone;
    Federation moves;  // the moves that may be taken there (enabled)
  };
  std::vector<Piece> waits;
  std::vector<Take> takes;
  for (const auto& rule : plan.rules) {
    if (rule.transition) {
      if (!reachability_) continue;  // permissive moves: plant guards only
      const Federation enabled = graph_.enabled(graph_.transitions(plan.discrete)[*rule.transition]);
      for (const DBM& zone : rule.zone)
        if (reachable(zone, plan.discrete)) takes.push_back({zone, enabled});
      continue;
    }
    for (const DBM& zone : rule.zone) {
      if (!reachable(zone, plan.discrete)) continue;
      Bounds bounds = bounds_of(zone, true);
      Federation now(zone);
      now.intersect(moves);
      if (reachability_ || bounds.unreachable.empty() || now.is_empty()) {
        waits.push_back({zone, std::move(bounds)});
        continue;
      }
      for (const DBM& part : now)
        if (reachable(part, plan.discrete)) takes.push_back({part, moves});
      Federation rest(zone);
      rest.subtract(now);
      for (const DBM& part : rest)
        if (reachable(part, plan.discrete)) waits.push_back({part, bounds_of(part, true)});
    }
  }

  // Where the controller enters Advance in this state: a piece starting with
  // an open lower end needs an Advance edge (and, for a take piece, its
  // "soon" location) only if the delay can reach it from there.
  Federation advance_points(dimension_);
  for (const auto& w : waits) advance_points.add(w.bounds.advance_points);
  auto entered_by_delay = [&](const DBM& next) {
    if (next.is_empty()) return false;
    Federation f(next);
    f.intersect(advance_points);
    return !f.is_empty();
  };

  int& piece = pieces_;
  for (const auto& [zone, bounds] : waits) {
    ++piece;
    const std::string ztext = zone_text(zone, plan.discrete);
    const DBM next = just_before(zone);
    const std::string w = location("W" + std::to_string(piece), false, false,
                                   models::join(bounds.invariant, " && "), brief + ": wait while " + ztext);
    edge(decide_, w, conjunction({test, ztext}), "", std::string(prefix) + "moved = false");
    if (entered_by_delay(next))
      edge(advance_, w, conjunction({test, zone_text(next, plan.discrete)}), "", "");
    for (const auto& [guard, to_decide] : bounds.switches)
      edge(w, to_decide ? decide_ : advance_, conjunction({not_moved, guard}), "", "");
    resync(w);
    for (const auto& [points, allowed] : bounds.owed) obligation(w, plan.discrete, points, allowed);
    for (const auto& [points, bound] : bounds.unreachable)
      obligation(w, plan.discrete, points, Federation(dimension_), bound);
    for (const auto& bound : bounds.strict) strict_used_.push_back(w + ": " + bound);
  }
  for (const auto& [zone, enabled] : takes) {
    ++piece;
    const std::string ztext = zone_text(zone, plan.discrete);
    const std::string t =
        location("T" + std::to_string(piece), false, true, "", brief + ": take the move now, in " + ztext);
    edge(decide_, t, conjunction({test, ztext}), "", std::string(prefix) + "moved = false");
    resync(t);
    obligation(t, plan.discrete, Federation(zone), enabled);
    const DBM next = just_before(zone);
    if (!entered_by_delay(next)) continue;
    // Reached by a delay at the piece's open lower end: take it in the
    // piece, within one time unit if it is unbounded. Its upper bounds are
    // the invariant; at a strict one the controller switches to Decide.
    Federation entry(next);
    entry.intersect(advance_points);
    entry.intersect(context);
    Bounds bounds = bounds_of(zone, false, &entry);
    std::vector<std::string> invariant = bounds.invariant;
    if (invariant.empty()) {
      invariant.push_back("z <= 1");
      uses_soon_clock_ = true;
    }
    const std::string s = location("S" + std::to_string(piece), false, false, models::join(invariant, " && "),
                                   brief + ": take the move soon, in " + ztext);
    edge(advance_, s, conjunction({test, zone_text(next, plan.discrete)}), "",
         invariant.back() == "z <= 1" ? "z = 0" : "");
    for (const auto& [guard, to_decide] : bounds.switches)
      if (to_decide) edge(s, decide_, conjunction({not_moved, guard}), "", "");
    resync(s);
    obligation(s, plan.discrete, Federation(zone), enabled);
    for (const auto& [points, bound] : bounds.unreachable)
      obligation(s, plan.discrete, points, Federation(dimension_), bound);
    for (const auto& bound : bounds.strict) strict_used_.push_back(s + ": " + bound);
  }
  for (const DBM& zone : plan.won) {
    if (!reachable(zone, plan.discrete)) continue;
    edge(decide_, won_, conjunction({test, zone_text(zone, plan.discrete)}), "",
         std::string(prefix) + "moved = false");
    const DBM next = just_before(zone);
    if (entered_by_delay(next))
      edge(advance_, won_, conjunction({test, zone_text(next, plan.discrete)}), "", "");
  }
}

// A state where time cannot pass (urgent or committed locations, urgent
// channels): the plant's guards decide; the controller only follows, at
// every point. Nothing waits on the controller here, so a point outside the
// strategy's domain blocks nothing: the objective's checks see where the
// plant goes from it. Quiet states (no goal point) are one Decide edge per
// group (quiet_tests_), and a plant move into one does not even wake the
// controller; in the others goal points lead to Won.
void Builder::encode_instant_state(const Plan& plan) {
  if (passive_.empty()) {
    passive_ =
        location("Passive", false, false, "", "a state where time cannot pass: the plant's guards decide");
    resync(passive_);
    for (const auto& test : quiet_tests_)
      edge(decide_, passive_, test, "", std::string(prefix) + "moved = false");
  }
  std::set<std::string> guards;
  for (const DBM& zone : plan.won)
    if (reachable(zone, plan.discrete)) guards.insert(zone_text(zone, plan.discrete));
  if (guards.empty()) return;  // quiet
  const std::string test = state_test(plan.discrete);
  edge(decide_, passive_, test, "", std::string(prefix) + "moved = false");
  if (guards.count("true")) guards = {"true"};
  for (const auto& guard : guards)
    edge(decide_, won_, conjunction({test, guard}), "", std::string(prefix) + "moved = false");
}

void Builder::classify_edges() {
  std::set<DiscreteId> seen;
  for (const auto& node : nodes_of(result_)) {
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
        if (!reachable(zone, plan.discrete)) continue;
        models::Edge copy = original;
        std::vector<std::string> parts;
        if (!blank(original.guard.text)) parts.push_back("(" + models::trimmed(original.guard.text) + ")");
        parts.push_back(std::string(prefix) + "pid == " + std::to_string(instance.process));
        for (const auto& s : checked.selections)
          parts.push_back(s.name +
                          " == " + std::to_string(instance.bindings[static_cast<std::size_t>(s.binding)]));
        parts.push_back(test);
        parts.push_back(zone_text(zone, plan.discrete));
        copy.guard.text = conjunction(parts);
        copy.guard.modified = true;
        copy.id.clear();
        copy.comments.text = "gotiga controller: allowed when " + zone_text(zone, plan.discrete);
        copies_by_edge_[{process.template_index, checked.document_index}].push_back(std::move(copy));
        ++copies_;
      }
    }
  }
}

CheckedClosedLoop Builder::build() {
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
  // Only states and pieces the closed loop can reach are encoded.
  explored(graph_.initial_discrete());
  std::set<DiscreteId> quiet;
  {
    std::map<DiscreteId, const Plan*> plan_of;
    for (const auto& plan : plans_) plan_of[plan.discrete] = &plan;
    for (const auto& [d, zone] : explored_) {
      if (zone.is_empty() || graph_.delay_allowed(d)) continue;
      auto it = plan_of.find(d);
      if (it == plan_of.end() || !zone.intersects(it->second->won)) quiet.insert(d);
    }
  }
  compute_state_tests(quiet);
  std::erase_if(plans_, [&](const Plan& plan) { return !state_tests_.count(plan.discrete); });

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
      const std::string own = models::trimmed(e.assignment.text);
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
          const std::string own = models::trimmed(e.guard.text);
          e.guard.text = (own.empty() ? std::string() : "(" + own + ") && ") + "(" +
                         models::join(kept_for, " || ") + ")";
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
    loop.queries.push_back({"A[] " + p, "every state of the closed loop satisfies the safety condition",
                            Method::before_goal, true, false});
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
    RecheckQuery query{"A[] not (" + models::join(obligation_texts_, " || ") + ")",
                       "wherever the controller stops time, a move of the strategy is enabled",
                       Method::before_goal, false, false};
    query.obligations = true;
    if (obligation_texts_.size() < obligations_.size()) query.formula = "// too long to write as a query";
    loop.queries.push_back(std::move(query));
  }
  loop.obligations = obligations_;
  loop.strict_invariants = strict_used_;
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
  // not foresee is refused here rather than exported. The re-check reuses
  // the checked system (of a copy of the network, which stays put).
  auto checked_network = std::make_shared<const models::Network>(net);
  models::Diagnostics diagnostics;
  auto system = std::make_shared<lang::CheckedSystem>(lang::check_network(*checked_network, diagnostics));
  const lang::CheckedSystem& checked = *system;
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
  return {std::move(loop), std::move(checked_network), std::move(system)};
}

}  // namespace

CheckedClosedLoop build_checked_controller(ZoneGraph& graph, const GameResult& result,
                                           const Strategy& strategy, const Objective& objective,
                                           const ControllerOptions& options) {
  Builder builder(graph, result, strategy, objective, options);
  return builder.build();
}

ClosedLoop build_controller(ZoneGraph& graph, const GameResult& result, const Strategy& strategy,
                            const Objective& objective, const ControllerOptions& options) {
  return build_checked_controller(graph, result, strategy, objective, options).loop;
}

}  // namespace gotiga::solver::game
