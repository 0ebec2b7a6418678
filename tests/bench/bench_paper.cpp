// The paper's planner: the per-sequence iteration and whole plans with branch and bound.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "cellfly/core/scenario_error.hpp"

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "fixtures.hpp"

namespace {

using namespace cellfly;

void BM_AlternatingIteration(benchmark::State& state) {
  const core::SequenceProblem p = bench::wave_chain(static_cast<int>(state.range(0)));
  long iterations = 0;
  for (auto _ : state) {
    const auto r = core::paper::alternate_handovers(p);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["sweeps"] = static_cast<double>(iterations);
}
BENCHMARK(BM_AlternatingIteration)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);

bool feasible(const core::Scenario& sc) {
  return core::AssociationGraph(sc).feasibility() == core::PlanStatus::Planned;
}

// One pass over 64 seeded feasible instances per L: the distribution of plan times (the mean
// alone hides the heavy tail of dense layouts, where many sequences tie).
void plan_pool(benchmark::State& state, core::Layout layout, const core::paper::SequenceSearchOptions& options = {}) {
  const auto pool = bench::paper_instances(static_cast<std::size_t>(state.range(0)), 64, feasible, layout);
  std::vector<double> ms;
  double sequences = 0.0;
  int limit_hits = 0;
  for (auto _ : state) {
    ms.clear();
    for (const core::Scenario& sc : pool) {
      core::paper::PaperPlanner planner(options);
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const auto r = planner.plan(sc);
        sequences += static_cast<double>(r.stats.sequences_evaluated);
        benchmark::DoNotOptimize(r.length);
      } catch (const core::LimitError&) {
        ++limit_hits;
      }
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) { return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))]; };
  state.counters["median_ms"] = at(0.5);
  state.counters["p90_ms"] = at(0.9);
  state.counters["max_ms"] = ms.back();
  state.counters["seq_per_plan"] = sequences / static_cast<double>(pool.size());
  state.counters["limit_hits"] = limit_hits;
}

void BM_PaperPlanUniform(benchmark::State& state) { plan_pool(state, core::Layout::Uniform); }
void BM_PaperPlanHex(benchmark::State& state) { plan_pool(state, core::Layout::Hex); }
// The same pools without the union-optimum floor (prefix bounds alone), capped at 200,000
// partial sequences per plan so that the tail shows as limit_hits instead of minutes.
void BM_PaperPlanUniformNoFloor(benchmark::State& state) {
  core::paper::SequenceSearchOptions o;
  o.optimum_floor = false;
  o.max_expansions = 200000;
  plan_pool(state, core::Layout::Uniform, o);
}
BENCHMARK(BM_PaperPlanUniform)->DenseRange(10, 30, 5)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPlanUniformNoFloor)->DenseRange(10, 30, 5)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPlanHex)->DenseRange(10, 30, 5)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
