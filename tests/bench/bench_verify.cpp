// Cost of each part of the verification layer on one 20-GBS association sequence (a fixed
// seeded zig-zag chain), next to the paper's alternating iteration on the same sequence
// (figures in docs/verification.md).
//
//   ninja -C build bench_verify && ./build/tests/bench/bench_verify
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/geometry/certificates.hpp"
#include "cellfly/verify/dual_bound.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/nlopt_sequence_solver.hpp"
#include "cellfly/verify/verifier.hpp"
#include "fixtures.hpp"

namespace {

using namespace cellfly;
using geometry::Vec2;


struct Fixture {
  core::SequenceProblem problem = bench::zigzag_chain20(7);
  core::paper::AlternatingResult planner = core::paper::alternate_handovers(problem);
  std::vector<Vec2> warm{planner.points.begin() + 1, planner.points.end() - 1};
  verify::SequenceSolution ipopt = verify::solve_with_ipopt(problem, &warm);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

std::vector<int> sequence20() {
  std::vector<int> s(20);
  for (int i = 0; i < 20; ++i) s[static_cast<std::size_t>(i)] = i;
  return s;
}

void BM_AlternatingIteration(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(core::paper::alternate_handovers(f.problem));
  state.counters["sweeps"] = static_cast<double>(f.planner.iterations);
}

void BM_Ipopt(benchmark::State& state) {
  const Fixture& f = fixture();
  verify::SequenceSolution s;
  for (auto _ : state) {
    s = verify::solve_with_ipopt(f.problem, &f.warm);
    benchmark::DoNotOptimize(s);
  }
  state.counters["iterations"] = static_cast<double>(s.iterations);
  state.counters["kkt_error"] = s.kkt_error;
  state.counters["excess_planner_m"] = f.planner.length - s.length;
}

void BM_IpoptColdStart(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(verify::solve_with_ipopt(f.problem));
}

void BM_NloptSlsqp(benchmark::State& state) {
  const Fixture& f = fixture();
  verify::SequenceSolution s;
  for (auto _ : state) {
    s = verify::solve_with_nlopt(f.problem, &f.warm);
    benchmark::DoNotOptimize(s);
  }
  state.counters["evaluations"] = static_cast<double>(s.iterations);
  state.counters["rel_diff_ipopt"] = verify::relative_difference(s.length, f.ipopt.length);
}

void BM_BendPointSolver(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(core::sequence_exact::solve_sequence_exactly(f.problem));
}

// The closed form of math.md section 5 at Ipopt's dual point y.
void BM_DualBoundClosedForm(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(verify::dual_lower_bound(f.problem, f.ipopt.multipliers));
}

// y from the legs of Ipopt's path, repaired by supergradient steps where legs vanish.
void BM_DualBoundFromPath(benchmark::State& state) {
  const Fixture& f = fixture();
  verify::DualBound b;
  for (auto _ : state) {
    b = verify::dual_bound_from_path(f.problem, f.ipopt.points, &f.ipopt.multipliers);
    benchmark::DoNotOptimize(b);
  }
  state.counters["repair_steps"] = b.repair_steps;
  state.counters["gap_m"] = f.ipopt.length - b.lower_bound;
}

void BM_Certificates(benchmark::State& state) {
  const Fixture& f = fixture();
  geometry::PathCertificate c;
  for (auto _ : state) {
    c = geometry::certify_path(f.problem.start, f.problem.goal, f.problem.disks, f.ipopt.points);
    benchmark::DoNotOptimize(c);
  }
  state.counters["pass"] = c.pass() ? 1 : 0;
}

// The whole per-sequence verification: the iteration, then verify_sequence (bend-point
// solver, Ipopt, NLopt, dual bounds, certificates on both paths).
void BM_VerifySequence(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::vector<verify::NamedSolver> solvers = verify::default_solvers();
  const std::vector<int> seq = sequence20();
  verify::SequenceVerification v;
  for (auto _ : state) {
    const core::paper::AlternatingResult planner = core::paper::alternate_handovers(f.problem);
    v = verify::verify_sequence(f.problem, seq, planner, solvers, {});
    benchmark::DoNotOptimize(v);
  }
  state.counters["relative_gap"] = v.relative_gap;
  state.counters["solver_spread"] = v.solver_spread;
}

// Planner time / Ipopt time, measured side by side (alternating 50 solves each).
void BM_PlannerOverIpopt(benchmark::State& state) {
  const Fixture& f = fixture();
  using clock = std::chrono::steady_clock;
  double planner_s = 0.0;
  double ipopt_s = 0.0;
  for (auto _ : state) {
    for (int k = 0; k < 50; ++k) {
      auto t0 = clock::now();
      benchmark::DoNotOptimize(core::paper::alternate_handovers(f.problem));
      auto t1 = clock::now();
      benchmark::DoNotOptimize(verify::solve_with_ipopt(f.problem, &f.warm));
      auto t2 = clock::now();
      planner_s += std::chrono::duration<double>(t1 - t0).count();
      ipopt_s += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  state.counters["planner_over_ipopt"] = planner_s / ipopt_s;
}

}  // namespace

BENCHMARK(BM_AlternatingIteration)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptColdStart)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NloptSlsqp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BendPointSolver)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualBoundClosedForm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualBoundFromPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Certificates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerifySequence)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlannerOverIpopt)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
