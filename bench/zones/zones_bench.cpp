// Zone kernels at dimensions 3, 6, 10, 16 (dimension = number of clocks + 1 for the reference
// clock). Inputs are pre-generated random zones (fixed seed), cycled through so that no single
// input dominates; the copy of the input is part of the timed work (see BM_Copy for its cost).

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gotiga/solver/zones/dbm.hpp"
#include "gotiga/solver/zones/federation.hpp"

namespace gotiga::zones {
namespace {

constexpr int kPool = 64;
constexpr int K = 20;

class Inputs {
 public:
  explicit Inputs(std::uint32_t dim) : dim_(dim), rng_(1234 + dim) {
    for (int k = 0; k < kPool; ++k) zones_.push_back(zone());
    for (int k = 0; k < kPool; ++k) constraints_.push_back(cutting_constraint(zones_[k]));
  }

  // A non-empty zone with about 2·dim random constraints (diagonals included).
  DBM zone() {
    for (;;) {
      DBM z = DBM::universal(dim_);
      for (std::uint32_t s = 0; s < 2 * dim_; ++s) {
        auto [i, j] = pair();
        const int c = uniform(-K / 2, K);
        const Bound b = uniform(0, 1) ? Bound::weak(c) : Bound::strict(c);
        if (z.satisfies_some(i, j, b)) z.constrain(i, j, b);
      }
      if (!z.is_empty()) return z;
    }
  }

  // A constraint that cuts z without emptying it.
  ClockConstraint cutting_constraint(const DBM& z) {
    for (;;) {
      auto [i, j] = pair();
      const Bound b = Bound::strict(uniform(-K / 2, K));
      if (b < z.at(i, j) && z.satisfies_some(i, j, b)) return {i, j, b};
    }
  }

  // A zone meeting `other` (so that subtraction and Pred_t do real work).
  DBM zone_meeting(const DBM& other) {
    for (;;) {
      DBM z = zone();
      if (z.intersects(other) && !other.is_subset_of(z)) return z;
    }
  }

  Federation federation(int members) {
    Federation f(dim_);
    for (int k = 0; k < members; ++k) f.append(zone());
    return f;
  }

  std::uint32_t dim() const { return dim_; }
  const DBM& zone_at(std::size_t k) const { return zones_[k % kPool]; }
  const ClockConstraint& constraint_at(std::size_t k) const { return constraints_[k % kPool]; }

 private:
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::pair<std::uint32_t, std::uint32_t> pair() {
    const auto i = static_cast<std::uint32_t>(uniform(0, static_cast<int>(dim_) - 1));
    auto j = static_cast<std::uint32_t>(uniform(0, static_cast<int>(dim_) - 2));
    if (j >= i) ++j;
    return {i, j};
  }

  std::uint32_t dim_;
  std::mt19937_64 rng_;
  std::vector<DBM> zones_;
  std::vector<ClockConstraint> constraints_;
};

std::uint32_t dimension_of(const benchmark::State& state) {
  return static_cast<std::uint32_t>(state.range(0));
}

void BM_Copy(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::size_t k = 0;
  for (auto _ : state) {
    DBM z(in.zone_at(k++));
    benchmark::DoNotOptimize(z);
  }
}

void BM_Constrain(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::size_t k = 0;
  for (auto _ : state) {
    DBM z(in.zone_at(k));
    benchmark::DoNotOptimize(z.constrain(in.constraint_at(k)));
    ++k;
  }
}

void BM_Up(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::size_t k = 0;
  for (auto _ : state) {
    DBM z(in.zone_at(k++));
    z.up();
    benchmark::DoNotOptimize(z);
  }
}

void BM_Down(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::size_t k = 0;
  for (auto _ : state) {
    DBM z(in.zone_at(k++));
    z.down();
    benchmark::DoNotOptimize(z);
  }
}

// Inclusion that holds (the whole matrix is compared) …
void BM_InclusionTrue(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::vector<DBM> smaller;
  for (int k = 0; k < kPool; ++k) {
    DBM z(in.zone_at(k));
    z.constrain(in.constraint_at(k));
    smaller.push_back(z);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(smaller[k % kPool].is_subset_of(in.zone_at(k)));
    ++k;
  }
}

// … and between unrelated zones (early exit).
void BM_InclusionRandom(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.zone_at(k).is_subset_of(in.zone_at(k + 7)));
    ++k;
  }
}

// DBM − DBM for intersecting pairs.
void BM_SubtractZones(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::vector<DBM> others;
  for (int k = 0; k < kPool; ++k) others.push_back(in.zone_meeting(in.zone_at(k)));
  std::size_t k = 0;
  std::size_t pieces = 0;
  for (auto _ : state) {
    Federation d = subtract(in.zone_at(k), others[k % kPool]);
    pieces += d.size();
    benchmark::DoNotOptimize(d);
    ++k;
  }
  state.counters["pieces"] = benchmark::Counter(static_cast<double>(pieces) / static_cast<double>(k));
}

// Federation (4 zones) − federation (4 zones).
void BM_SubtractFederations(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::vector<Federation> a, b;
  for (int k = 0; k < 16; ++k) {
    a.push_back(in.federation(4));
    Federation f(in.dim());
    for (const DBM& z : a.back()) f.append(in.zone_meeting(z));
    b.push_back(std::move(f));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    Federation d = a[k % 16] - b[k % 16];
    benchmark::DoNotOptimize(d);
    ++k;
  }
}

// Pred_t(G, B) with G of 2 zones and B of 2 zones, each bad zone meeting the past of G.
void BM_PredT(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::vector<Federation> good, bad;
  std::size_t result_size = 0;
  for (int k = 0; k < 16; ++k) {
    good.push_back(in.federation(2));
    Federation down(good.back());
    down.down();
    Federation f(in.dim());
    for (int j = 0; j < 2; ++j) {
      for (;;) {
        DBM z = in.zone();
        if (down.intersects(z)) {
          f.append(std::move(z));
          break;
        }
      }
    }
    bad.push_back(std::move(f));
    result_size += predecessor_safe_delay(good.back(), bad.back()).size();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    Federation p = predecessor_safe_delay(good[k % 16], bad[k % 16]);
    benchmark::DoNotOptimize(p);
    ++k;
  }
  state.counters["result_zones"] = benchmark::Counter(static_cast<double>(result_size) / 16.0);
}

// Federation::reduce on fragments as the game solver produces them: a zone cut into pieces by
// another (then merged back across the cut), the other's part inside, and two unrelated zones.
void BM_Reduce(benchmark::State& state) {
  Inputs in(dimension_of(state));
  std::vector<Federation> inputs;
  std::size_t before = 0, after = 0;
  for (int k = 0; k < 16; ++k) {
    const DBM whole = in.zone();
    const DBM cut = in.zone_meeting(whole);
    Federation f = subtract(whole, cut);
    DBM inside(whole);
    inside.intersect(cut);
    f.append(std::move(inside));
    f.append(in.zone());
    f.append(in.zone());
    before += f.size();
    Federation reduced(f);
    reduced.reduce();
    after += reduced.size();
    inputs.push_back(std::move(f));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    Federation f(inputs[k % 16]);
    f.reduce();
    benchmark::DoNotOptimize(f);
    ++k;
  }
  state.counters["zones_in"] = benchmark::Counter(static_cast<double>(before) / 16.0);
  state.counters["zones_out"] = benchmark::Counter(static_cast<double>(after) / 16.0);
}

void BM_ExtrapolateMaxBounds(benchmark::State& state) {
  Inputs in(dimension_of(state));
  const std::vector<std::int32_t> max(in.dim(), K / 2);
  std::size_t k = 0;
  for (auto _ : state) {
    DBM z(in.zone_at(k++));
    z.extrapolate_max_bounds(max);
    benchmark::DoNotOptimize(z);
  }
}

#define GOTIGA_ZONE_DIMS ->Arg(3)->Arg(6)->Arg(10)->Arg(16)
BENCHMARK(BM_Copy) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_Constrain) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_Up) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_Down) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_InclusionTrue) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_InclusionRandom) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_SubtractZones) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_SubtractFederations) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_PredT) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_Reduce) GOTIGA_ZONE_DIMS;
BENCHMARK(BM_ExtrapolateMaxBounds) GOTIGA_ZONE_DIMS;

}  // namespace
}  // namespace gotiga::zones

BENCHMARK_MAIN();
