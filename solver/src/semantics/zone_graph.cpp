// Discrete semantics (interleaving, binary and broadcast synchronisation,
// committed/urgent locations, urgent channels, select, invariants, range
// errors) and the symbolic forward/backward steps over zones.

#include "gotiga/solver/semantics/zone_graph.hpp"

#include <algorithm>
#include <sstream>

#include "gotiga/models/limits.hpp"
#include "gotiga/solver/zones/diagonal_extrapolation.hpp"
#include "semantics/clock_bounds.hpp"
#include "semantics/edge_dispatch.hpp"
#include "semantics/zone_interner.hpp"

namespace gotiga::solver {

using zones::Bound;
using zones::DBM;
using zones::Federation;

static_assert(Bound::max_constant == models::max_clock_constant,
              "the front ends refuse clock constants beyond the zones' range");

namespace {

std::string beyond_the_range(std::int64_t constant) {
  return "clock constant " + std::to_string(constant < 0 ? -constant : constant) +
         " is beyond the supported range: clock constants are at most " +
         std::to_string(Bound::max_constant) + " (the range of gotiga's clock zones)";
}

bool beyond(const lang::Expression& e) {
  return e.constant && (*e.constant > Bound::max_constant || *e.constant < -Bound::max_constant);
}

Bound make_bound(std::int32_t constant, bool strict, const models::SourceLocation& where) {
  if (constant > Bound::max_constant || constant < -Bound::max_constant)
    throw ModelError(where, beyond_the_range(constant));
  return strict ? Bound::strict(constant) : Bound::weak(constant);
}

// Enumerates the cartesian product of an edge's select ranges.
bool next_binding(const lang::CheckedEdge& edge, std::vector<std::int32_t>& bindings) {
  for (std::size_t k = edge.selections.size(); k-- > 0;) {
    const auto& s = edge.selections[k];
    auto& b = bindings[static_cast<std::size_t>(s.binding)];
    if (b < s.upper) {
      ++b;
      return true;
    }
    b = s.lower;
  }
  return false;
}

}  // namespace

void check_clock_constants(const lang::Constraint& constraint) {
  for (const auto& node : constraint.nodes)
    if (node.kind == lang::ConstraintNode::Kind::clock && beyond(node.clock.bound))
      throw ModelError(node.clock.where, beyond_the_range(*node.clock.bound.constant));
}

void check_clock_constants(const lang::Update& update) {
  for (const auto& step : update.steps)
    if (step.kind == lang::UpdateStep::Kind::clock_reset && beyond(step.value))
      throw ModelError(step.value.where, beyond_the_range(*step.value.constant));
}

std::optional<models::Diagnostic> clock_limit_exceeded(const lang::CheckedSystem& system) {
  const auto count = static_cast<std::size_t>(system.clock_count());  // with the reference clock
  if (count <= DBM::max_dimension) return std::nullopt;
  const lang::Clock& first_beyond = system.clocks[DBM::max_dimension];
  return models::Diagnostic{models::Severity::error, first_beyond.where,
                            "too many clocks: the model has " + std::to_string(count - 1) +
                                ", the zone library supports at most " +
                                std::to_string(DBM::max_dimension - 1) + " (clock '" + first_beyond.name +
                                "' is the first beyond the limit)"};
}

std::optional<std::string> select_limit_exceeded(const lang::CheckedSystem& system, std::size_t limit) {
  if (limit == 0) return std::nullopt;
  for (const auto& proc : system.processes) {
    for (const auto& edge : proc.edges) {
      std::size_t product = 1;
      for (const auto& sel : edge.selections) {
        const auto values = static_cast<std::size_t>(std::max<std::int64_t>(
            0, static_cast<std::int64_t>(sel.upper) - static_cast<std::int64_t>(sel.lower) + 1));
        product = values > 0 && product > limit / values ? limit + 1 : product * values;
      }
      if (product > limit)
        return (edge.document && edge.document->select.origin.line > 0
                    ? edge.document->select.origin.to_string() + ": "
                    : std::string()) +
               "the select of the edge " + proc.name + "." +
               proc.locations[static_cast<std::size_t>(edge.source)].name + " -> " + proc.name + "." +
               proc.locations[static_cast<std::size_t>(edge.target)].name + " has more than " +
               std::to_string(limit) + " bindings (the limit of edge instances per expanded state)";
    }
  }
  return std::nullopt;
}

ZoneGraph::ZoneGraph(const lang::CheckedSystem& system, ZoneGraphOptions options)
    : system_(system),
      dimension_(static_cast<std::uint32_t>(std::max(1, system.clock_count()))),
      extrapolation_(options.extrapolation),
      cache_transitions_(options.cache_transitions),
      max_successors_(options.max_successors),
      has_urgent_channels_(std::any_of(system.channels.begin(), system.channels.end(),
                                       [](const lang::Channel& c) { return c.urgent; })),
      shared_zones_(std::make_unique<ZoneInterner>()),
      dispatch_(std::make_unique<EdgeDispatch>(system)),
      store_(system.processes.size(), system.variables.size()),
      evaluator_(system.program) {
  if (!system.unanalysed.empty()) {
    const auto& u = system.unanalysed.front();
    throw ModelError(u.where, "the model uses " + u.construct +
                                  ", which the symbolic semantics does not analyse (verification refused)");
  }
  if (system.has_process_priorities || system.has_channel_priorities)
    throw ModelError({}, "process/channel priorities are not supported by the symbolic semantics");
  if (auto limit = clock_limit_exceeded(system)) throw ModelError(limit->where, limit->message);
  if (auto limit = select_limit_exceeded(system, max_successors_))
    throw models::ResourceLimit(*limit, models::LimitKind::successors);
  compute_clock_bounds(options);
  if (diagonal_ && extrapolation_ != Extrapolation::none) {
    // Diagonal constraints: Extra_M with global bounds, splitting zones by the
    // diagonal constraints (docs/model-checking.md); without constant
    // diagonal constraints to split by, no extrapolation.
    if (!bounds_->diagonals_constant()) {
      extrapolation_ = Extrapolation::none;
    } else {
      extrapolation_ = Extrapolation::max_bounds;
      diagonals_ = bounds_->diagonals();
      // After a reset to r, x - y ≺ c becomes a bound r - c on y: M must cover it.
      const std::int64_t reach = bounds_->largest_reset();
      for (const auto& g : diagonals_)
        for (const std::uint32_t k : {g.i, g.j}) {
          const std::int64_t needed = std::abs(static_cast<std::int64_t>(g.bound.constant())) + reach;
          maximal_[k] = static_cast<std::int32_t>(
              std::min<std::int64_t>(Bound::max_constant, std::max<std::int64_t>(maximal_[k], needed)));
        }
    }
  }
}

ZoneGraph::~ZoneGraph() = default;

void ZoneGraph::compute_clock_bounds(const ZoneGraphOptions& options) {
  bounds_ = std::make_unique<ClockBoundsAnalysis>(system_, dimension_);
  ClockBoundsAnalysis& analysis = *bounds_;
  for (const auto& p : system_.processes) {
    for (const auto& l : p.locations) {
      check_clock_constants(l.invariant);
      analysis.add(l.invariant, false);
    }
    for (const auto& e : p.edges) {
      check_clock_constants(e.guard);
      check_clock_constants(e.update);
      analysis.add(e.guard, analysis.may_receive_broadcast(e.sync));
      for (const auto& step : e.update.steps)
        if (step.kind == lang::UpdateStep::Kind::clock_reset) analysis.add_reset(step);
    }
  }
  for (const auto* c : options.extra_constraints)
    if (c) {
      check_clock_constants(*c);
      analysis.add(*c, true);
    }
  lower_ = analysis.lower();
  upper_ = analysis.upper();
  diagonal_ = analysis.diagonal();
  maximal_.resize(lower_.size());
  for (std::size_t k = 0; k < lower_.size(); ++k) maximal_[k] = std::max(lower_[k], upper_[k]);
  if (options.local_bounds) analysis.compute_local(options.extra_constraints);
  local_lower_.resize(dimension_);
  local_upper_.resize(dimension_);
  local_maximal_.resize(dimension_);
}

lang::EvaluationContext ZoneGraph::context(DiscreteId state, const std::int32_t* bindings) const {
  lang::EvaluationContext ctx;
  ctx.state = store_.variables(state).data();
  ctx.locations = store_.locations(state).data();
  ctx.location_count = static_cast<std::int32_t>(store_.location_count());
  ctx.bindings = bindings;
  return ctx;
}

ZoneGraph::DiscreteInfo& ZoneGraph::info(DiscreteId state) {
  if (state >= infos_.size()) {
    info_bytes_ += (store_.size() - infos_.size()) * sizeof(DiscreteInfo);
    infos_.resize(store_.size());  // a deque: references to the others stay valid
  }
  DiscreteInfo& inf = infos_[state];
  if (inf.invariant) return inf;
  DBM invariant = DBM::universal(dimension_);
  const auto locs = store_.locations(state);
  bool urgent = false;
  for (std::size_t p = 0; p < system_.processes.size(); ++p) {
    const auto& loc = system_.processes[p].locations[static_cast<std::size_t>(locs[p])];
    urgent = urgent || loc.urgent || loc.committed;
    inf.committed = inf.committed || loc.committed;
    if (loc.invariant.is_true()) continue;
    Federation f(dimension_);
    try {
      f = evaluate(loc.invariant, state);
    } catch (const lang::EvaluationError& e) {
      throw ModelError(e.where(), "run-time error in the invariant of " + system_.processes[p].name + "." +
                                      loc.name + " (" + e.where().to_string() + "): " + e.message() +
                                      " in state " + describe_discrete(state));
    }
    if (f.size() > 1)
      throw ModelError(loc.invariant.where,
                       "invariant '" + loc.invariant.text + "' of " + system_.processes[p].name + "." +
                           loc.name + " is not convex in state " + describe_discrete(state) +
                           " (disjunctions of clock constraints are not supported in invariants)");
    if (f.is_empty()) {
      invariant.set_empty();
    } else {
      invariant.intersect(f.zones().front());
    }
  }
  inf.invariant = shared_zones_->intern(std::move(invariant));
  inf.delay_allowed = !urgent;
  inf.urgency_known = !has_urgent_channels_;
  return inf;
}

const DBM& ZoneGraph::invariant(DiscreteId state) {
  return *info(state).invariant;
}

bool ZoneGraph::delay_allowed(DiscreteId state) {
  DiscreteInfo& inf = info(state);
  if (!inf.urgency_known) {
    // Enabled urgent channels are known once the transitions are. Without the
    // cache they go to a scratch list, so that the most recent state's list
    // (which the caller may be iterating) stays intact.
    if (cache_transitions_) {
      transitions(state);
    } else {
      std::vector<Transition> scratch;
      compute_transitions(state, inf, scratch);
      inf.urgency_known = true;
    }
  }
  return inf.delay_allowed;
}

bool ZoneGraph::committed(DiscreteId state) {
  return info(state).committed;
}

DiscreteId ZoneGraph::initial_discrete() {
  const auto locs = system_.initial_locations();
  const auto vars = system_.initial_state();
  return store_.intern(locs, vars);
}

SymbolicState ZoneGraph::initial() {
  const DiscreteId d = initial_discrete();
  DBM zone = DBM::zero(dimension_);
  if (!zone.intersect(invariant(d))) return {d, std::move(zone)};
  parts_.clear();
  close_forward(d, std::move(zone), parts_);
  // All clocks are equal: no diagonal constraint cuts the zone.
  if (parts_.size() != 1) throw ModelError({}, "internal: the initial zone was split");
  return {d, std::move(parts_.front())};
}

void ZoneGraph::close_forward(DiscreteId state, DBM zone, std::vector<DBM>& out) {
  if (zone.is_empty()) return;
  if (delay_allowed(state)) {
    zone.up();
    zone.intersect(invariant(state));
  }
  extrapolate(state, std::move(zone), out);
}

void ZoneGraph::extrapolate(DiscreteId state, DBM zone, std::vector<DBM>& out) {
  if (zone.is_empty()) return;
  if (!diagonals_.empty()) {
    zones::extrapolate_max_bounds_split(zone, maximal_, diagonals_, out);
    return;
  }
  extrapolate(state, zone);
  out.push_back(std::move(zone));
}

void ZoneGraph::extrapolate(DiscreteId state, DBM& zone) {
  if (zone.is_empty() || extrapolation_ == Extrapolation::none) return;
  if (!bounds_->has_local() || !diagonals_.empty()) return extrapolate(zone);
  // Clocks not compared before their next reset have −∞ bounds here: the
  // extrapolation frees them.
  bounds_->local_bounds(store_.locations(state).data(), local_lower_.data(), local_upper_.data());
  if (extrapolation_ == Extrapolation::max_bounds) {
    for (std::size_t k = 0; k < dimension_; ++k)
      local_maximal_[k] = std::max(local_lower_[k], local_upper_[k]);
    zone.extrapolate_max_bounds(local_maximal_);
  } else {
    zone.extrapolate_lu_bounds(local_lower_, local_upper_);
  }
}

void ZoneGraph::extrapolate(DBM& zone) const {
  if (zone.is_empty()) return;
  switch (extrapolation_) {
    case Extrapolation::none:
      break;
    case Extrapolation::max_bounds:
      zone.extrapolate_max_bounds(maximal_);
      break;
    case Extrapolation::lu_bounds:
      zone.extrapolate_lu_bounds(lower_, upper_);
      break;
  }
}

Federation ZoneGraph::evaluate(const lang::Constraint& constraint, DiscreteId state, bool negate,
                               const DBM* zone) {
  if (constraint.is_true()) return negate ? Federation(dimension_) : Federation::universal(dimension_);
  return evaluate_node(constraint, constraint.root, state, negate, zone, nullptr);
}

Federation ZoneGraph::evaluate_node(const lang::Constraint& c, std::int32_t node, DiscreteId state,
                                    bool negate, const DBM* zone, const std::int32_t* bindings) {
  using K = lang::ConstraintNode::Kind;
  const auto& n = c.nodes[static_cast<std::size_t>(node)];
  const auto all = [&] { return Federation::universal(dimension_); };
  const auto none = [&] { return Federation(dimension_); };
  switch (n.kind) {
    case K::constant_true:
      return negate ? none() : all();
    case K::constant_false:
      return negate ? all() : none();
    case K::discrete: {
      const bool v = evaluator_.holds(n.discrete, context(state, bindings));
      return v != negate ? all() : none();
    }
    case K::clock: {
      const lang::ClockBound b = evaluator_.evaluate(n.clock, context(state, bindings));
      if (b.i < 0 || b.j < 0 || static_cast<std::uint32_t>(b.i) >= dimension_ ||
          static_cast<std::uint32_t>(b.j) >= dimension_)
        throw ModelError(n.clock.where, "clock index out of range in a clock constraint");
      Bound bound = make_bound(b.bound, b.strict, n.clock.where);
      std::uint32_t i = static_cast<std::uint32_t>(b.i), j = static_cast<std::uint32_t>(b.j);
      if (negate) {
        bound = bound.complement();
        std::swap(i, j);
      }
      if (i == j) return (Bound::le_zero() <= bound) ? all() : none();
      DBM z = DBM::universal(dimension_);
      z.constrain(i, j, bound);
      return Federation(std::move(z));
    }
    case K::conjunction:
    case K::disjunction: {
      const bool conj = (n.kind == K::conjunction) != negate;
      Federation acc = conj ? all() : none();
      for (std::int32_t child : n.children) {
        Federation f = evaluate_node(c, child, state, negate, zone, bindings);
        if (conj) {
          acc.intersect(f);
          if (acc.is_empty()) break;
        } else {
          acc.add(std::move(f));
        }
      }
      return acc;
    }
    case K::deadlock:
    case K::not_deadlock: {
      if (!zone) throw ModelError(c.where, "'deadlock' is only allowed in query predicates");
      Federation dl = deadlocked(state, *zone);
      const bool want_deadlock = (n.kind == K::deadlock) != negate;
      if (want_deadlock) return dl;
      Federation rest = all();
      rest.subtract(dl);
      return rest;
    }
  }
  return all();
}

const std::vector<Transition>& ZoneGraph::transitions(DiscreteId state) {
  DiscreteInfo& inf = info(state);
  // compute_transitions may grow infos_ and cached_transitions_ (deques: `inf` and the lists stay put).
  if (!cache_transitions_) {
    if (recent_state_ != state) {
      recent_transitions_.clear();
      recent_state_ = no_state;
      compute_transitions(state, inf, recent_transitions_);
      recent_state_ = state;
      inf.urgency_known = true;
    }
    return recent_transitions_;
  }
  if (state >= cached_transitions_.size()) cached_transitions_.resize(store_.size());
  std::vector<Transition>& cached = cached_transitions_[state];
  if (!inf.transitions_computed) {
    compute_transitions(state, inf, cached);
    cached.shrink_to_fit();  // kept for the graph's lifetime
    info_bytes_ += sizeof(cached);
    for (const Transition& t : cached)
      info_bytes_ += sizeof(Transition) + t.edges.size() * sizeof(EdgeInstance) +
                     t.resets.size() * sizeof(lang::ClockReset);
    inf.transitions_computed = true;
    inf.urgency_known = true;
  }
  return cached;
}

namespace {
struct Candidate {
  EdgeInstance edge;
  Federation guard;
  std::int32_t channel = -1;
  bool committed_process = false;
  explicit Candidate(std::uint32_t dimension) : guard(dimension) {}
};
}  // namespace

void ZoneGraph::compute_transitions(DiscreteId state, DiscreteInfo& inf, std::vector<Transition>& out) {
  using Dir = lang::Synchronisation::Direction;
  // Copies: interning targets may move the store's storage.
  const auto locs_span = store_.locations(state);
  const std::vector<std::int32_t> locs(locs_span.begin(), locs_span.end());
  const auto vars_span = store_.variables(state);
  const std::vector<std::int32_t> source_variables(vars_span.begin(), vars_span.end());
  std::vector<Candidate> internal, senders, receivers;
  std::vector<std::uint32_t> leaving;
  // Counts the work of this expansion against the limit before it is done.
  std::size_t enumerated = 0;
  auto enumerate = [&](std::size_t count, const char* what) {
    if (max_successors_ == 0) return;
    enumerated = count > max_successors_ - std::min(enumerated, max_successors_) ? max_successors_ + 1
                                                                                 : enumerated + count;
    if (enumerated > max_successors_)
      throw models::ResourceLimit("expanding the state " + describe_discrete(state) +
                                      " enumerates more than " + std::to_string(max_successors_) + " " + what,
                                  models::LimitKind::successors);
  };
  for (std::size_t p = 0; p < system_.processes.size(); ++p) {
    const auto& proc = system_.processes[p];
    const bool proc_committed = proc.locations[static_cast<std::size_t>(locs[p])].committed;
    dispatch_->candidates(p, locs[p], source_variables.data(), leaving);
    for (const std::uint32_t e : leaving) {
      const auto& edge = proc.edges[e];
      // While some process is committed, an internal edge of another process
      // cannot fire (emit drops it): its guard need not be evaluated.
      if (inf.committed && !proc_committed && edge.sync.direction == Dir::none) continue;
      std::vector<std::int32_t> bindings(static_cast<std::size_t>(edge.binding_count), 0);
      for (const auto& s : edge.selections) bindings[static_cast<std::size_t>(s.binding)] = s.lower;
      bool empty_range = false;
      for (const auto& s : edge.selections) empty_range = empty_range || s.lower > s.upper;
      if (empty_range) continue;
      do {
        enumerate(1, "edge instances and synchronisations (edges times the bindings of their selects)");
        Candidate cand(dimension_);
        cand.edge = {static_cast<std::int32_t>(p), static_cast<std::int32_t>(e), bindings};
        cand.committed_process = proc_committed;
        try {
          cand.guard = edge.guard.is_true() ? Federation::universal(dimension_)
                                            : evaluate_node(edge.guard, edge.guard.root, state, false,
                                                            nullptr, bindings.data());
          if (cand.guard.is_empty()) continue;
          if (edge.sync.direction != Dir::none) {
            const auto ch = evaluator_.evaluate(edge.sync.channel, context(state, bindings.data()));
            if (ch < 0 || ch >= static_cast<std::int64_t>(system_.channels.size()))
              throw lang::EvaluationError(
                  edge.document ? edge.document->synchronisation.origin : models::SourceLocation{},
                  "channel index out of range");
            cand.channel = static_cast<std::int32_t>(ch);
          }
        } catch (const lang::EvaluationError& error) {
          fail_in_edge(error, state, {cand.edge});
        }
        (edge.sync.direction == Dir::none   ? internal
         : edge.sync.direction == Dir::send ? senders
                                            : receivers)
            .push_back(std::move(cand));
      } while (next_binding(edge, bindings));
    }
  }

  const bool any_committed = inf.committed;
  std::vector<std::int32_t> new_locations(locs.begin(), locs.end());
  std::vector<std::int32_t> new_variables;
  std::vector<lang::ClockReset> resets;

  // Builds the transition for one choice of participants; drops it if the
  // target invariant's discrete part is false.
  auto emit = [&](std::vector<const Candidate*> parts, Federation guard, std::int32_t channel,
                  bool broadcast) {
    if (guard.is_empty()) return;
    if (any_committed) {
      bool involves = false;
      for (const auto* c : parts) involves = involves || c->committed_process;
      if (!involves) return;
    }
    std::vector<EdgeInstance> edges;
    for (const auto* c : parts) edges.push_back(c->edge);
    new_variables = source_variables;
    std::copy(locs.begin(), locs.end(), new_locations.begin());
    resets.clear();
    bool controllable = true;
    try {
      for (const auto* c : parts) {
        const auto& edge = system_.processes[static_cast<std::size_t>(c->edge.process)]
                               .edges[static_cast<std::size_t>(c->edge.edge)];
        controllable = controllable && edge.controllable;
        new_locations[static_cast<std::size_t>(c->edge.process)] = edge.target;
        if (edge.update.empty()) continue;
        lang::EvaluationContext ctx;
        ctx.state = new_variables.data();
        ctx.locations = locs.data();
        ctx.location_count = static_cast<std::int32_t>(locs.size());
        ctx.bindings = c->edge.bindings.data();
        evaluator_.apply(edge.update, new_variables, ctx, resets);
      }
    } catch (const lang::EvaluationError& error) {
      fail_in_edge(error, state, edges);
    }
    for (const auto& r : resets)
      if (r.clock <= 0 || static_cast<std::uint32_t>(r.clock) >= dimension_ || r.value < 0 ||
          r.value > Bound::max_constant)
        throw ModelError({}, "invalid clock reset (clock " + std::to_string(r.clock) + " := " +
                                 std::to_string(r.value) + ") in transition " + describe_edge(edges.front()));
    const DiscreteId target = store_.intern(new_locations, new_variables);
    if (invariant(target).is_empty()) return;  // discrete part of the target invariant is false
    Transition t;
    t.source = state;
    t.target = target;
    t.edges = std::move(edges);
    t.channel = channel;
    t.broadcast = broadcast;
    t.controllable = controllable;
    t.guard = shared_zones_->intern(std::move(guard));
    t.resets = resets;
    if (channel >= 0 && system_.channels[static_cast<std::size_t>(channel)].urgent) {
      for (const auto& g : *t.guard)
        if (!(g == DBM::universal(dimension_)))
          throw ModelError({}, "clock guard on an edge synchronising on urgent channel '" +
                                   system_.channels[static_cast<std::size_t>(channel)].name + "' (" +
                                   describe_transition(t) + "); UPPAAL forbids this");
      inf.delay_allowed = false;
    }
    out.push_back(std::move(t));
  };

  for (const auto& c : internal) emit({&c}, c.guard, -1, false);

  for (const auto& s : senders) {
    const auto& channel = system_.channels[static_cast<std::size_t>(s.channel)];
    if (!channel.broadcast) {
      for (const auto& r : receivers) {
        if (r.channel != s.channel || r.edge.process == s.edge.process) continue;
        enumerate(1, "edge instances and synchronisations (pairs of sender and receiver)");
        Federation g = s.guard;
        g.intersect(r.guard);
        emit({&s, &r}, std::move(g), s.channel, false);
      }
      continue;
    }
    // Broadcast: every process other than the sender takes one of its enabled
    // receiving edges, or none when (and where) none is enabled.
    std::vector<std::vector<const Candidate*>> options;  // per receiving process; nullptr = none
    std::vector<Federation> none_guard;
    for (std::size_t q = 0; q < system_.processes.size(); ++q) {
      if (static_cast<std::int32_t>(q) == s.edge.process) continue;
      std::vector<const Candidate*> opts;
      Federation any(dimension_);
      for (const auto& r : receivers)
        if (r.channel == s.channel && r.edge.process == static_cast<std::int32_t>(q)) {
          opts.push_back(&r);
          any.add(r.guard);
        }
      if (opts.empty()) continue;
      Federation rest = Federation::universal(dimension_);
      rest.subtract(any);
      if (!rest.is_empty()) opts.push_back(nullptr);
      options.push_back(std::move(opts));
      none_guard.push_back(std::move(rest));
    }
    std::size_t combinations = 1;  // saturates just beyond the limit
    for (const auto& opts : options)
      combinations = combinations > (max_successors_ + 1) / opts.size() ? max_successors_ + 1
                                                                        : combinations * opts.size();
    enumerate(combinations, "edge instances and synchronisations (combinations of broadcast receivers)");
    std::vector<std::size_t> choice(options.size(), 0);
    while (true) {
      std::vector<const Candidate*> parts{&s};
      Federation g = s.guard;
      for (std::size_t k = 0; k < options.size() && !g.is_empty(); ++k) {
        const Candidate* c = options[k][choice[k]];
        if (c) {
          parts.push_back(c);
          g.intersect(c->guard);
        } else {
          g.intersect(none_guard[k]);
        }
      }
      emit(parts, std::move(g), s.channel, true);  // options are in process order: receivers stay sorted
      std::size_t k = 0;
      for (; k < options.size(); ++k) {
        if (++choice[k] < options[k].size()) break;
        choice[k] = 0;
      }
      if (k == options.size()) break;
    }
  }
}

Federation ZoneGraph::post(const Transition& t, const DBM& zone, bool delay_and_extrapolate) {
  Federation result(dimension_);
  const DBM& inv = invariant(t.target);
  for (const DBM& g : *t.guard) {
    DBM z = zone;
    if (!z.intersect(g)) continue;
    for (const auto& r : t.resets) z.reset(static_cast<std::uint32_t>(r.clock), r.value);
    if (!z.intersect(inv)) continue;
    if (!delay_and_extrapolate) {
      result.append(std::move(z));
      continue;
    }
    parts_.clear();
    close_forward(t.target, std::move(z), parts_);
    for (DBM& part : parts_) result.append(std::move(part));
  }
  return result;
}

void ZoneGraph::successors(DiscreteId state, const DBM& zone, std::vector<Successor>& out) {
  out.clear();
  const auto& ts = transitions(state);
  for (std::uint32_t k = 0; k < ts.size(); ++k) {
    const Transition& t = ts[k];
    if (t.guard->size() != 1) {
      Federation f = post(t, zone);
      for (const DBM& z : f) out.push_back({k, t.target, z});
      continue;
    }
    // The usual case (a convex guard) without a temporary federation.
    DBM z = zone;
    if (!z.intersect(t.guard->zones().front())) continue;
    for (const auto& r : t.resets) z.reset(static_cast<std::uint32_t>(r.clock), r.value);
    if (!z.intersect(invariant(t.target))) continue;
    parts_.clear();
    close_forward(t.target, std::move(z), parts_);
    for (DBM& part : parts_) out.push_back({k, t.target, std::move(part)});
  }
}

bool ZoneGraph::holds_discretely(const lang::Constraint& constraint, DiscreteId state, bool negate) {
  using K = lang::ConstraintNode::Kind;
  if (constraint.is_true()) return !negate;
  const auto ctx = context(state, nullptr);
  // Clock-free NNF formula: evaluate the tree directly.
  auto eval = [&](auto&& self, std::int32_t node) -> bool {
    const auto& n = constraint.nodes[static_cast<std::size_t>(node)];
    switch (n.kind) {
      case K::constant_true:
        return true;
      case K::constant_false:
        return false;
      case K::discrete:
        return evaluator_.holds(n.discrete, ctx);
      case K::conjunction:
        for (std::int32_t c : n.children)
          if (!self(self, c)) return false;
        return true;
      case K::disjunction:
        for (std::int32_t c : n.children)
          if (self(self, c)) return true;
        return false;
      default:
        throw ModelError(constraint.where,
                         "internal: holds_discretely on a constraint with clocks or deadlock");
    }
  };
  return eval(eval, constraint.root) != negate;
}

Federation ZoneGraph::predecessor(const Transition& t, const Federation& target) {
  Federation x = target;
  x.intersect(invariant(t.target));
  for (std::size_t k = t.resets.size(); k-- > 0 && !x.is_empty();) {
    const auto c = static_cast<std::uint32_t>(t.resets[k].clock);
    const std::int32_t v = t.resets[k].value;
    x.constrain(c, 0, Bound::weak(v));
    x.constrain(0, c, Bound::weak(-v));
    x.free(c);
  }
  x.intersect(*t.guard);
  x.intersect(invariant(t.source));
  return x;
}

Federation ZoneGraph::enabled(const Transition& t) {
  return predecessor(t, Federation::universal(dimension_));
}

Federation ZoneGraph::deadlocked(DiscreteId state, const DBM& zone) {
  // Extrapolated zones may stick out of the invariant: only real points count.
  // The delays considered are all those the invariant allows, not only those
  // inside `zone` (which may be a restricted zone).
  Federation result(zone);
  result.intersect(invariant(state));
  if (result.is_empty()) return result;
  const bool delay = delay_allowed(state);
  const auto& ts = transitions(state);
  for (const auto& t : ts) {
    Federation e = enabled(t);
    if (e.is_empty()) continue;
    if (delay) e.down();  // down ∩ invariant stays inside it: invariants are convex
    result.subtract(e);
    if (result.is_empty()) break;
  }
  return result;
}

std::vector<std::string> ZoneGraph::clock_names() const {
  std::vector<std::string> names;
  for (const auto& c : system_.clocks) names.push_back(c.name);
  while (names.size() < dimension_) {
    std::string name = "x";
    name += std::to_string(names.size());
    names.push_back(std::move(name));
  }
  return names;
}

std::string ZoneGraph::describe_zone(const DBM& zone) const {
  const auto names = clock_names();
  return zones::to_constraint_string(zone, names);
}

std::string ZoneGraph::describe_discrete(DiscreteId state) const {
  const auto locs = store_.locations(state);
  const auto vars = store_.variables(state);
  return system_.describe_discrete({locs.begin(), locs.end()}, {vars.begin(), vars.end()});
}

std::string ZoneGraph::describe_edge(const EdgeInstance& e) const {
  return system_.describe_edge(e.process, e.edge, e.bindings);
}

std::string ZoneGraph::describe_transition(const Transition& t) const {
  std::string s;
  for (std::size_t k = 0; k < t.edges.size(); ++k) s += (k ? ", " : "") + describe_edge(t.edges[k]);
  return s;
}

void ZoneGraph::fail_in_edge(const lang::EvaluationError& error, DiscreteId state,
                             const std::vector<EdgeInstance>& edges) const {
  std::string where;
  for (std::size_t k = 0; k < edges.size(); ++k) where += (k ? ", " : "") + describe_edge(edges[k]);
  throw ModelError(error.where(), "run-time error of the model: " + error.message() + " (at " +
                                      error.where().to_string() + ") in transition " + where +
                                      " from state " + describe_discrete(state));
}

std::size_t ZoneGraph::memory_bytes() const {
  return store_.memory_bytes() + info_bytes_ + shared_zones_->memory_bytes();
}

}  // namespace gotiga::solver
