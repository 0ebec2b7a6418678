// The outage-tolerant methods on the paper's maps with L = 30 stations (uniform in
// 3 km x 3 km, R = 500 m, 30 m/s), side by side in one run:
//   build/tests/bench/bench_outage --benchmark_min_time=0.5
// BM_OutagePlan: exact outage planning (`outage`) at T_max = 0 and 5 s, cycling through the
// instances; `median_cpu_ms` is the median CPU time of one plan over every plan timed.
// BM_SequenceExact / BM_OutageSequence: the per-sequence solve of today's problem P3(B)
// (sequence_exact) and of the outage problem at T_max = 5 s on the same sequences (the optimal
// sequences of the coverage-only problem on the instances).
// BM_OutageDp: the grid baseline at T_max = 5 s for a grid step (m); `excess_pct` is its mean
// length above the exact outage optimum.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage/outage_problem.hpp"
#include "cellfly/core/outage/outage_solver.hpp"
#include "cellfly/core/outage_dp/outage_dp_planner.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace {

using namespace cellfly::core;

constexpr std::uint64_t kCampaign = 20240611;
constexpr std::size_t kInstances = 16;
constexpr double kMaxOutage = 5.0;  // s

struct OutageInstance {
  Scenario scenario;
  std::vector<int> sequence;  ///< the coverage-only optimum's association sequence
  double outage_optimum = 0.0;
};

// The first 16 seeded instances with L = 30 that the coverage-only problem solves.
const std::vector<OutageInstance>& instances() {
  static std::vector<OutageInstance> list;
  if (!list.empty()) return list;
  LayoutOptions o;
  o.layout = Layout::Uniform;
  o.stations = 30;
  for (std::uint64_t i = 0; list.size() < kInstances && i < 100 * kInstances; ++i) {
    Scenario sc = generate_instance(o, instance_seed(kCampaign, i));
    const PlanResult best = visibility::VisibilityPlanner().plan(sc);
    if (!best.feasible() || best.sequence.size() < 2) continue;
    Scenario limited = sc;
    limited.outage.max_duration_s = kMaxOutage;
    const PlanResult outage = outage::OutagePlanner().plan(limited);
    list.push_back({std::move(sc), best.sequence, outage.length});
  }
  return list;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of this thread, s (the machine is shared: wall time includes other jobs' time).
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_OutagePlan(benchmark::State& state) {
  const auto& list = instances();
  const double t_max = static_cast<double>(state.range(0));
  std::vector<double> cpu;
  std::vector<double> wall;
  std::size_t i = 0;
  for (auto _ : state) {
    Scenario sc = list[i++ % list.size()].scenario;
    sc.outage.max_duration_s = t_max;
    const double c0 = thread_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(outage::OutagePlanner().plan(sc));
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(thread_cpu_s() - c0);
  }
  state.counters["median_cpu_ms"] = 1e3 * median(cpu);
  state.counters["max_cpu_ms"] = 1e3 * *std::max_element(cpu.begin(), cpu.end());
  state.counters["median_wall_ms"] = 1e3 * median(wall);
}

void BM_SequenceExact(benchmark::State& state) {
  const auto& list = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    const OutageInstance& inst = list[i++ % list.size()];
    benchmark::DoNotOptimize(
        sequence_exact::solve_sequence_exactly(make_sequence_problem(inst.scenario, inst.sequence)));
  }
}

void BM_OutageSequence(benchmark::State& state) {
  const auto& list = instances();
  std::size_t i = 0;
  for (auto _ : state) {
    const OutageInstance& inst = list[i++ % list.size()];
    Scenario sc = inst.scenario;
    sc.outage.max_duration_s = kMaxOutage;
    benchmark::DoNotOptimize(
        outage::solve_outage_sequence(outage::make_outage_problem(sc, inst.sequence, outage::outage_lengths(sc))));
  }
}

void BM_OutageDp(benchmark::State& state) {
  const auto& list = instances();
  outage_dp::OutageDpOptions options;
  options.grid = static_cast<double>(state.range(0));
  double excess = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const OutageInstance& inst = list[i++ % list.size()];
    Scenario sc = inst.scenario;
    sc.outage.max_duration_s = kMaxOutage;
    const PlanResult r = outage_dp::OutageDpPlanner(options).plan(sc);
    if (r.feasible()) {
      excess += r.length / inst.outage_optimum - 1.0;
      plans += 1.0;
    }
  }
  state.counters["excess_pct"] = plans > 0.0 ? 100.0 * excess / plans : 0.0;
}

}  // namespace

// Whole multiples of the 16 instances, so that each counts alike.
BENCHMARK(BM_OutagePlan)->Arg(0)->Arg(5)->Iterations(32)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SequenceExact)->Iterations(320)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OutageSequence)->Iterations(320)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OutageDp)->Arg(100)->Arg(50)->Iterations(16)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
