// mtl2ta kernels: compiling observers (quantifiers over growing domains),
// the reference evaluator and the observer runner on long words.
#include <benchmark/benchmark.h>

#include <random>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/mtl2ta/grounding.hpp"
#include "gotiga/mtl2ta/observer.hpp"
#include "gotiga/mtl2ta/parser.hpp"
#include "support/observer_runner.hpp"

namespace {

using namespace gotiga::mtl2ta;

Vocabulary objects(int n) {
  Vocabulary v;
  Domain d{"Object", {}};
  for (int i = 0; i < n; ++i) {
    std::string name = "o";
    name += std::to_string(i);
    d.objects.push_back(name);
  }
  v.domains = {d};
  v.durative_actions = {{"pick", {"Object"}}};
  v.fluents = {{"Holding", {"Object"}}};
  return v;
}

Constraint eq10(const Vocabulary& v) {
  gotiga::models::Diagnostics d;
  auto f = ground(parse_formula("G (!Calibrated -> !F[0,10] exists (Object p) Perf(pick(p)))"), v, d);
  return Constraint{"eq10", f, {}};
}

void BM_CompileEq10OverDomain(benchmark::State& state) {
  Vocabulary v = objects(static_cast<int>(state.range(0)));
  Constraint c = eq10(v);
  for (auto _ : state) {
    gotiga::models::Diagnostics d;
    benchmark::DoNotOptimize(compile_observers({c}, d));
  }
}
BENCHMARK(BM_CompileEq10OverDomain)->Arg(1)->Arg(16)->Arg(256);

TimedWord random_word(std::size_t n) {
  std::mt19937 rng(7);
  TimedWord w;
  Time t(0);
  for (std::size_t i = 0; i < n; ++i) {
    t = t + Time(static_cast<std::int64_t>(rng() % 4), 2);
    std::set<std::string> atoms;
    if (rng() % 2) atoms.insert("Calibrated");
    if (rng() % 5 == 0) atoms.insert("Perf(pick(o0))");
    w.push_back(Position{t, atoms, ""});
  }
  return w;
}

void BM_EvaluatorEq10(benchmark::State& state) {
  Vocabulary v = objects(1);
  Constraint c = eq10(v);
  TimedWord w = random_word(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(holds(*c.formula, w));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EvaluatorEq10)->Arg(100)->Arg(1000);

void BM_RunnerEq10(benchmark::State& state) {
  Vocabulary v = objects(1);
  Constraint c = eq10(v);
  gotiga::models::Diagnostics d;
  ObserverSet set = compile_observers({c}, d);
  TimedWord w = random_word(static_cast<std::size_t>(state.range(0)));
  std::vector<Valuation> vals;
  for (const auto& p : w) vals.push_back(valuation_of(p, v, set.observers[0].atoms));
  for (auto _ : state) {
    ObserverRunner run(set.observers[0], 1);
    for (std::size_t i = 0; i < w.size(); ++i) run.step(w[i].time, vals[i]);
    benchmark::DoNotOptimize(run.violated());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RunnerEq10)->Arg(100)->Arg(1000);

// Bounded-obligation observers as K (slots per window operator) grows: the
// compile time, and the observer's size as counters (locations, edges, clocks).
void BM_CompileObligationsK(benchmark::State& state, const char* text) {
  Vocabulary v;
  v.domains = {Domain{"Object", {"o1"}}};
  v.durative_actions = {{"pick", {"Object"}}};
  v.fluents = {{"Holding", {"Object"}}};  // Parked: a platform global
  gotiga::models::Diagnostics d;
  Constraint c{"c", ground(parse_formula(text), v, d), {}};
  ObserverOptions options;
  options.obligations = static_cast<int>(state.range(0));
  ObserverSet set;
  for (auto _ : state) {
    gotiga::models::Diagnostics cd;
    set = compile_observers({c}, cd, options);
    benchmark::DoNotOptimize(set);
  }
  const Observer& o = set.observers.at(0);
  state.counters["locations"] = static_cast<double>(o.location_count());
  state.counters["edges"] = static_cast<double>(o.edge_count());
  state.counters["clocks"] = o.clocks;
}
BENCHMARK_CAPTURE(BM_CompileObligationsK, F12, "G (occ(e_pick(o1)) -> F[1,2] Parked)")
    ->DenseRange(1, 6)
    ->Arg(8);
BENCHMARK_CAPTURE(BM_CompileObligationsK, O25, "G (occ(s_pick(o1)) -> O[2,5] Parked)")
    ->DenseRange(1, 6)
    ->Arg(8);
BENCHMARK_CAPTURE(BM_CompileObligationsK, G25, "G (Parked -> G[2,5] !Holding(o1))")->DenseRange(1, 6)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
