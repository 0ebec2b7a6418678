// The seed's planner: the per-sequence iteration and whole plans with branch and bound.
#include <benchmark/benchmark.h>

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

bool feasible(const core::Scenario& sc) { return core::AssociationGraph(sc).feasibility() == core::PlanStatus::Planned; }

// Mean over a pool of 32 seeded feasible instances per L (one plan per benchmark iteration).
void plan_pool(benchmark::State& state, core::Layout layout) {
  const auto pool = bench::paper_instances(static_cast<std::size_t>(state.range(0)), 32, feasible, layout);
  std::size_t i = 0;
  long evaluated = 0;
  for (auto _ : state) {
    core::paper::PaperPlanner planner;
    const auto r = planner.plan(pool[i++ % pool.size()]);
    evaluated += r.stats.sequences_evaluated;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["sequences_per_plan"] = static_cast<double>(evaluated) / static_cast<double>(state.iterations());
}

void BM_PaperPlanUniform(benchmark::State& state) { plan_pool(state, core::Layout::Uniform); }
void BM_PaperPlanHex(benchmark::State& state) { plan_pool(state, core::Layout::Hex); }
BENCHMARK(BM_PaperPlanUniform)->DenseRange(10, 30, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPlanHex)->DenseRange(10, 30, 5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
