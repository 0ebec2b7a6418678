// Cost of the exact certificates on 20-GBS association sequences, next to the paper's
// alternating iteration on the same sequences, and what the certificates say about the paper
// planner's answers (figures in docs/certificates.md).
//
//   ninja -C build bench_certificates && ./build/tests/bench/bench_certificates
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/certificates.hpp"
#include "fixtures.hpp"

namespace {

using namespace cellfly;
using geometry::Vec2;

// Arg 0: the shared wave chain of 20 disks. Arg k > 0: the zig-zag chain of seed k.
core::SequenceProblem chain20(std::int64_t arg) {
  return arg == 0 ? bench::wave_chain(20) : bench::zigzag_chain20(static_cast<std::uint64_t>(arg));
}

void BM_AlternatingIteration20(benchmark::State& state) {
  const core::SequenceProblem problem = chain20(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(core::paper::alternate_handovers(problem));
}

// Args: chain (see chain20), and the iteration's stopping tolerance as a power of ten
// (12: the default 1e-12). Counters describe the certified path.
void BM_CertifyPath20(benchmark::State& state) {
  const core::SequenceProblem problem = chain20(state.range(0));
  core::paper::AlternatingOptions options;
  options.tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  const auto path = core::paper::alternate_handovers(problem, options);
  geometry::PathCertificate c;
  for (auto _ : state) {
    c = geometry::certify_path(problem.start, problem.goal, problem.disks, path.points);
    benchmark::DoNotOptimize(c);
  }
  int turning = 0;
  double max_offset = 0.0;  // largest distance of a non-turning point from its neighbours' segment
  for (const auto& p : c.points) {
    if (p.proposition1.kind == geometry::HandoverPointKind::Turning) {
      ++turning;
    } else {
      max_offset = std::max(max_offset, p.proposition1.segment_distance);
    }
  }
  state.counters["handovers"] = static_cast<double>(c.points.size());
  state.counters["turning"] = turning;
  state.counters["inside_pass"] = c.inside.pass && c.handover_regions.pass ? 1 : 0;
  state.counters["prop1_failures"] = c.proposition1.failures;
  state.counters["kkt_failures"] = c.kkt.failures;
  state.counters["max_offset_m"] = max_offset;
  state.counters["sweeps"] = static_cast<double>(path.iterations);
  state.counters["shorter_than_default_m"] = core::paper::alternate_handovers(problem).length - path.length;
}

// A degenerate 20-GBS chain: disks exactly tangent (centres 2R apart on a line at 30 degrees),
// the path through the tangent points. Every point is exactly on two circles and collinear
// with its neighbours, so many decisions need the exact number types.
void BM_CertifyTangentChain20(benchmark::State& state) {
  const Vec2 dir(0.5 * 1.7320508075688772, 0.5);
  std::vector<geometry::Disk> disks;
  std::vector<Vec2> points{Vec2(-250.0, 0.0)};
  for (int k = 0; k < 20; ++k) disks.push_back({1000.0 * k * dir, 500.0});
  for (int k = 0; k < 19; ++k) points.push_back(geometry::Vec2((1000.0 * k + 500.0) * dir));
  points.push_back(disks.back().center + 250.0 * dir);
  points.front() = disks.front().center - 250.0 * dir;
  geometry::PathCertificate c;
  for (auto _ : state) {
    c = geometry::certify_path(points.front(), points.back(), disks, points);
    benchmark::DoNotOptimize(c);
  }
  state.counters["all_pass"] = c.pass() ? 1 : 0;
}

// Not a timing: the certificates on the paper planner's answers for seeded uniform instances
// of 10 stations (seeds 1..200; with 20 stations the sequence search itself takes about a
// second per instance). Fractions of handover points, or of paths for `paths_*`.
void BM_PlannerCensus(benchmark::State& state) {
  double paths = 0, points = 0, limited = 0, paths_pass = 0, paths_inside = 0;
  double inside = 0, prop1 = 0, kkt = 0, turning = 0, neither = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      core::LayoutOptions options;
      options.stations = 10;
      const core::Scenario scenario = core::generate_instance(options, seed);
      core::paper::PaperPlanner planner;
      core::PlanResult plan;
      try {
        plan = planner.plan(scenario);
      } catch (const core::LimitError&) {
        limited += 1;  // the sequence search hit its cap
        continue;
      }
      if (!plan.feasible() || plan.sequence.size() < 2) continue;
      const core::SequenceProblem problem = core::make_sequence_problem(scenario, plan.sequence);
      const auto c = geometry::certify_path(problem.start, problem.goal, problem.disks, plan.waypoints);
      paths += 1;
      paths_inside += c.inside.pass && c.handover_regions.pass;
      paths_pass += c.pass();
      for (const auto& p : c.points) {
        points += 1;
        inside += p.inside.pass;
        prop1 += p.proposition1.pass;
        kkt += p.kkt.pass;
        turning += p.proposition1.kind == geometry::HandoverPointKind::Turning;
        neither += p.proposition1.kind == geometry::HandoverPointKind::Neither;
      }
    }
  }
  state.counters["paths"] = paths;
  state.counters["search_capped"] = limited;
  state.counters["paths_inside"] = paths_inside / paths;
  state.counters["paths_all_pass"] = paths_pass / paths;
  state.counters["handovers"] = points;
  state.counters["inside"] = inside / points;
  state.counters["prop1_pass"] = prop1 / points;
  state.counters["kkt_pass"] = kkt / points;
  state.counters["turning"] = turning / points;
  state.counters["neither"] = neither / points;
}

}  // namespace

BENCHMARK(BM_AlternatingIteration20)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CertifyPath20)->ArgsProduct({{0, 1, 2, 3}, {12}})->Args({1, 15})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CertifyTangentChain20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlannerCensus)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
