// verify::check_trajectory on a prepared 100,000-station network (docs/verification.md
// section 10): a path along the optimum split into about 1,000 waypoints, and a 1,000-waypoint
// straight start-goal path that leaves the coverage. Preparing the network is not timed.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/verify/check_trajectory.hpp"

namespace {

using namespace cellfly;

struct Network {
  core::Scenario scenario;
  std::unique_ptr<verify::PreparedNetwork> prepared;
  verify::Trajectory along_optimum;
  verify::Trajectory straight;
};

const Network& network() {
  static const Network net = [] {
    Network n;
    core::LayoutOptions o;
    o.layout = core::Layout::Hex;
    o.stations = 100000;
    n.scenario = core::generate_instance(o, 7);
    n.prepared = std::make_unique<verify::PreparedNetwork>(n.scenario);
    const core::PlanResult opt = n.prepared->network().query(n.scenario.start, n.scenario.goal);
    const std::vector<core::Vec2>& w = opt.waypoints;
    const std::size_t per = std::max<std::size_t>(1, 999 / std::max<std::size_t>(1, w.size() - 1));
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      for (std::size_t j = 0; j < per; ++j) {
        n.along_optimum.waypoints.push_back(w[i] +
                                            (static_cast<double>(j) / static_cast<double>(per)) * (w[i + 1] - w[i]));
      }
    }
    n.along_optimum.waypoints.push_back(w.back());
    for (int i = 0; i < 1000; ++i) {
      n.straight.waypoints.push_back(n.scenario.start + (i / 999.0) * (n.scenario.goal - n.scenario.start));
    }
    return n;
  }();
  return net;
}

void run(benchmark::State& state, const verify::Trajectory& t) {
  const Network& n = network();
  core::global::QueryWorkspace workspace(n.prepared->network());
  for (auto _ : state) {
    const verify::TrajectoryCheck c = verify::check_trajectory(*n.prepared, workspace, n.scenario, t);
    benchmark::DoNotOptimize(c.feasible);
  }
  state.counters["waypoints"] = static_cast<double>(t.waypoints.size());
}

void BM_CheckAlongOptimum(benchmark::State& state) { run(state, network().along_optimum); }
void BM_CheckStraight(benchmark::State& state) { run(state, network().straight); }

BENCHMARK(BM_CheckAlongOptimum)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckStraight)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
