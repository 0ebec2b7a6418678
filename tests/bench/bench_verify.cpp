// Cost of each part of the verification layer on one 20-GBS association sequence (a fixed
// seeded zig-zag chain), next to the paper's alternating iteration on the same sequence
// (figures in docs/benchmarks/verify-sequence.md and docs/benchmarks/verify.md).
//
//   ninja -C build bench_verify && ./build/tests/bench/bench_verify
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/geometry/lens.hpp"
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

// The closed form of docs/math.md section 5 "Dual lower bound" at Ipopt's dual point y.
void BM_DualBoundClosedForm(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(verify::dual_lower_bound(f.problem, f.ipopt.multipliers));
}

// The dual bound side by side, at Ipopt's dual point y: the double-arithmetic evaluations the
// project had before the bounds were made rigorous (kept here only as the baseline), and the one
// routine now (directed rounding, core::sequence_exact::dual_lower_bound).
namespace old_double {

// core's former dual_lower_bound: each lens minimum by Lens::minimise_linear, plain doubles.
double plain(const core::SequenceProblem& p, const std::vector<Vec2>& y) {
  const std::size_t legs = p.disks.size();
  double bound = y[legs - 1].dot(p.goal) - y[0].dot(p.start);
  for (std::size_t n = 1; n < legs; ++n) {
    const Vec2 c = y[n - 1] - y[n];
    if (c.squaredNorm() == 0.0) continue;
    const geometry::Lens lens{p.disks[n - 1], p.disks[n]};
    bound += c.dot(lens.minimise_linear(c));
  }
  return bound;
}

// verify's former evaluation: relative to the start, with a rounding-margin estimate.
double with_margin(const core::SequenceProblem& p, std::vector<Vec2> y) {
  constexpr double u = std::numeric_limits<double>::epsilon();
  const std::size_t n_disks = p.disks.size();
  for (Vec2& v : y) {
    const double n = v.norm();
    if (n > 1.0) v /= n;
  }
  const Vec2 goal = p.goal - p.start;
  double bound = y[n_disks - 1].dot(goal);
  double magnitude = std::abs(bound);
  double margin = 0.0;
  for (std::size_t n = 0; n + 1 < n_disks; ++n) {
    const geometry::Lens lens{{p.disks[n].center - p.start, p.disks[n].radius},
                              {p.disks[n + 1].center - p.start, p.disks[n + 1].radius}};
    const Vec2 c = y[n] - y[n + 1];
    const Vec2 w = lens.minimise_linear(c);
    const double term = c.dot(w);
    bound += term;
    magnitude += std::abs(term);
    margin +=
        c.norm() * 64.0 * u * (w.norm() + lens.a.center.norm() + lens.a.radius + lens.b.center.norm() + lens.b.radius);
  }
  margin += 4.0 * static_cast<double>(n_disks + 1) * u * magnitude;
  return bound - margin;
}

}  // namespace old_double

void BM_DualBoundOldPlainDouble(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(old_double::plain(f.problem, f.ipopt.multipliers));
}

void BM_DualBoundOldMarginDouble(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(old_double::with_margin(f.problem, f.ipopt.multipliers));
}

void BM_DualBoundInterval(benchmark::State& state) {
  const Fixture& f = fixture();
  double b = 0.0;
  for (auto _ : state) {
    b = core::sequence_exact::dual_lower_bound(f.problem, f.ipopt.multipliers);
    benchmark::DoNotOptimize(b);
  }
  state.counters["old_minus_new_m"] = old_double::plain(f.problem, f.ipopt.multipliers) - b;
}

// The three evaluations alternated in one loop (10 rounds of 100 calls each per iteration), so
// that the ratios are measured under the same machine load, in thread CPU time (the machine is
// shared: wall time counts the time the thread waits for a core). Counters
// interval_over_plain and interval_over_margin.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_DualBoundRatios(benchmark::State& state) {
  const Fixture& f = fixture();
  double plain_s = 0.0;
  double margin_s = 0.0;
  double interval_s = 0.0;
  for (auto _ : state) {
    for (int round = 0; round < 10; ++round) {
      const double t0 = thread_cpu_seconds();
      for (int k = 0; k < 100; ++k) benchmark::DoNotOptimize(old_double::plain(f.problem, f.ipopt.multipliers));
      const double t1 = thread_cpu_seconds();
      for (int k = 0; k < 100; ++k) benchmark::DoNotOptimize(old_double::with_margin(f.problem, f.ipopt.multipliers));
      const double t2 = thread_cpu_seconds();
      for (int k = 0; k < 100; ++k) {
        benchmark::DoNotOptimize(core::sequence_exact::dual_lower_bound(f.problem, f.ipopt.multipliers));
      }
      const double t3 = thread_cpu_seconds();
      plain_s += t1 - t0;
      margin_s += t2 - t1;
      interval_s += t3 - t2;
    }
  }
  state.counters["interval_over_plain"] = interval_s / plain_s;
  state.counters["interval_over_margin"] = interval_s / margin_s;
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
BENCHMARK(BM_DualBoundOldPlainDouble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualBoundOldMarginDouble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualBoundInterval)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DualBoundRatios)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DualBoundFromPath)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Certificates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerifySequence)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlannerOverIpopt)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
