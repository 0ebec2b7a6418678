// Cost of the exact certificates on one 20-GBS association sequence, next to the paper's
// alternating iteration on the same sequence (figures in docs/certificates.md).
//
//   ninja -C build bench_certificates && ./build/tests/bench/bench_certificates

#include <benchmark/benchmark.h>

#include <cstdint>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/certificates.hpp"

namespace {

using cellfly::geometry::Disk;
using cellfly::geometry::Vec2;

// A chain of `n` disks of radius 500 m, centres 800 m apart along x with a seeded +-200 m
// vertical zig-zag, start and goal inside the end disks: the sequence is the chain itself.
cellfly::core::SequenceProblem chain(std::size_t n, std::uint64_t seed) {
  cellfly::core::Rng rng(seed);
  cellfly::core::SequenceProblem p;
  for (std::size_t k = 0; k < n; ++k) {
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    p.disks.push_back({{800.0 * static_cast<double>(k), side * rng.uniform(0.0, 200.0)}, 500.0});
  }
  p.start = p.disks.front().center + Vec2(-300.0, rng.uniform(-200.0, 200.0));
  p.goal = p.disks.back().center + Vec2(300.0, rng.uniform(-200.0, 200.0));
  return p;
}

void BM_AlternatingIteration20(benchmark::State& state) {
  const auto problem = chain(20, static_cast<std::uint64_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cellfly::core::paper::alternate_handovers(problem));
}

void BM_CertifyPath20(benchmark::State& state) {
  const auto problem = chain(20, static_cast<std::uint64_t>(state.range(0)));
  const auto path = cellfly::core::paper::alternate_handovers(problem);
  // Twice the planner's slack: its chord crossings lie on circles inflated by that slack.
  const cellfly::geometry::CertificateTolerance tol{2e-9, 2e-9, 1e-7};
  cellfly::geometry::PathCertificate c;
  for (auto _ : state) {
    c = cellfly::geometry::certify_path(problem.start, problem.goal, problem.disks, path.points, tol);
    benchmark::DoNotOptimize(c);
  }
  int turning = 0;
  for (const auto& p : c.points) turning += p.proposition1.kind == cellfly::geometry::HandoverPointKind::Turning;
  state.counters["handovers"] = static_cast<double>(c.points.size());
  state.counters["turning"] = turning;
  state.counters["all_pass"] = c.pass() ? 1 : 0;
  state.counters["inside_pass"] = c.inside.pass ? 1 : 0;
  state.counters["kkt_failures"] = c.kkt.failures;
}

// Not a timing: what the certificates say about the paper planner's answers on seeded
// uniform instances of 10 stations (seeds 1..200; with 20 stations the sequence search itself
// takes about a second per instance), as counters (fractions of handover points,
// or of paths for `paths_*`).
void BM_PlannerCensus(benchmark::State& state) {
  namespace geo = cellfly::geometry;
  const geo::CertificateTolerance same_as_planner{1e-9, 1e-9, 1e-7};
  const geo::CertificateTolerance twice_planner{2e-9, 2e-9, 1e-7};
  double paths = 0, points = 0, inside_1x = 0, inside_2x = 0, paths_inside_1x = 0, paths_inside_2x = 0;
  double prop1 = 0, kkt = 0, turning = 0, neither = 0, paths_all = 0, limited = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      cellfly::core::LayoutOptions options;
      options.stations = 10;
      const auto scenario = cellfly::core::generate_instance(options, seed);
      cellfly::core::paper::PaperPlanner planner;
      cellfly::core::PlanResult plan;
      try {
        plan = planner.plan(scenario);
      } catch (const cellfly::core::LimitError&) {
        limited += 1;  // the sequence search hit its cap
        continue;
      }
      if (!plan.feasible() || plan.sequence.size() < 2) continue;
      const auto problem = cellfly::core::make_sequence_problem(scenario, plan.sequence);
      const auto c1 = geo::certify_path(problem.start, problem.goal, problem.disks, plan.waypoints, same_as_planner);
      const auto c2 = geo::certify_path(problem.start, problem.goal, problem.disks, plan.waypoints, twice_planner);
      paths += 1;
      paths_inside_1x += c1.inside.pass;
      paths_inside_2x += c2.inside.pass;
      paths_all += c2.pass();
      for (std::size_t k = 0; k < c2.points.size(); ++k) {
        points += 1;
        inside_1x += c1.points[k].inside.pass;
        inside_2x += c2.points[k].inside.pass;
        prop1 += c2.points[k].proposition1.pass;
        kkt += c2.points[k].kkt.pass;
        turning += c2.points[k].proposition1.kind == geo::HandoverPointKind::Turning;
        neither += c2.points[k].proposition1.kind == geo::HandoverPointKind::Neither;
      }
    }
  }
  state.counters["paths"] = paths;
  state.counters["search_capped"] = limited;
  state.counters["handovers"] = points;
  state.counters["paths_inside_1x"] = paths_inside_1x / paths;
  state.counters["paths_inside_2x"] = paths_inside_2x / paths;
  state.counters["paths_all_pass_2x"] = paths_all / paths;
  state.counters["inside_1x"] = inside_1x / points;
  state.counters["inside_2x"] = inside_2x / points;
  state.counters["prop1_pass"] = prop1 / points;
  state.counters["kkt_pass"] = kkt / points;
  state.counters["turning"] = turning / points;
  state.counters["neither"] = neither / points;
}

}  // namespace

BENCHMARK(BM_PlannerCensus)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlternatingIteration20)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CertifyPath20)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
