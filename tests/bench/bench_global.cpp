// The global method at network scale: preprocessing and queries at L = 1,000 / 10,000 /
// 100,000 on hexagonal layouts with holes (inter-site distance 600, 800, 1000 m) and uniform
// ones, R = 500 m; and global against visibility side by side at L = 1,000.
//   build/tests/bench/bench_global                              (everything, a few minutes)
//   build/tests/bench/bench_global --benchmark_filter='Query/hex800'
// Times are per preprocessing, per query or per plan; the CPU column is the one to read on a
// shared machine. Counters: see each benchmark.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/global/global_planner.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace {

using namespace cellfly::core;

constexpr std::uint64_t kNetworkSeed = 4;
constexpr std::uint64_t kQuerySeed = 2024;

// Hexagonal sites at inter-site distance isd (10% jitter, 5% missing), or uniform sites at 2
// per km^2 (a box of L * 0.5 km^2); R = 500 m.
LayoutOptions layout(const std::string& name, std::size_t stations) {
  LayoutOptions o;
  o.stations = stations;
  o.radius = 500.0;
  if (name == "uniform") {
    o.layout = Layout::Uniform;
    o.width = o.height = std::sqrt(static_cast<double>(stations) * 0.5e6);
  } else {
    o.layout = Layout::Hex;
    o.isd = std::stod(name.substr(3));
  }
  return o;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double vm_hwm_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

// Query pairs on one network, drawn like generate_instance's start and goal: covered points
// (a random station, then a uniform point of its disk), the goal at least half the layout's
// diagonal from the start when such a point is found in 64 tries.
std::vector<std::pair<Vec2, Vec2>> query_pairs(const Scenario& sc, std::size_t count) {
  Rng rng(kQuerySeed);
  auto covered = [&] {
    const auto i = std::min(static_cast<std::size_t>(rng.uniform() * static_cast<double>(sc.stations.size())),
                            sc.stations.size() - 1);
    const double r = std::sqrt(rng.uniform()) * sc.stations[i].radius;
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    return Vec2(sc.stations[i].position + r * Vec2(std::cos(a), std::sin(a)));
  };
  Vec2 lo = sc.stations.front().position;
  Vec2 hi = lo;
  for (const Station& s : sc.stations) {
    lo = lo.cwiseMin(s.position);
    hi = hi.cwiseMax(s.position);
  }
  const double wanted = 0.5 * (hi - lo).norm();
  std::vector<std::pair<Vec2, Vec2>> pairs;
  while (pairs.size() < count) {
    const Vec2 s = covered();
    Vec2 t = covered();
    for (int k = 0; k < 64 && (t - s).norm() < wanted; ++k) {
      const Vec2 c = covered();
      if ((c - s).norm() > (t - s).norm()) t = c;
    }
    pairs.emplace_back(s, t);
  }
  return pairs;
}

struct Network {
  Scenario scenario;
  std::unique_ptr<global::GlobalNetwork> net;
  std::vector<std::pair<Vec2, Vec2>> pairs;
};

// One network at a time (the 100,000-station ones hold 50-150 MB each).
const Network& network(const std::string& name, std::size_t stations) {
  static std::pair<std::string, std::size_t> key;
  static Network n;
  if (!n.net || key != std::make_pair(name, stations)) {
    key = {name, stations};
    n.net.reset();
    n.scenario = generate_instance(layout(name, stations), kNetworkSeed);
    n.net = std::make_unique<global::GlobalNetwork>(n.scenario);
    n.pairs = query_pairs(n.scenario, 200);
  }
  return n;
}

// Building the network. Counters: power cells' portals, navigation-mesh cells, bytes held by
// the preprocessed structures, and the process's peak resident memory so far.
void BM_Preprocess(benchmark::State& state, std::string name) {
  const auto stations = static_cast<std::size_t>(state.range(0));
  const Scenario sc = generate_instance(layout(name, stations), kNetworkSeed);
  std::size_t bytes = 0;
  std::size_t mesh_cells = 0;
  std::size_t portals = 0;
  for (auto _ : state) {
    const global::GlobalNetwork net(sc);
    bytes = net.memory_bytes();
    mesh_cells = net.mesh().cells.size();
    portals = net.decomposition().portals.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["structures_MB"] = static_cast<double>(bytes) / 1048576.0;
  state.counters["mesh_cells"] = static_cast<double>(mesh_cells);
  state.counters["portals"] = static_cast<double>(portals);
  state.counters["peak_rss_MB"] = vm_hwm_mb();
}

// Queries on one preprocessed network, cycling through 200 pairs. Counters: the share that
// are feasible and the share answered by the straight segment, mean search nodes, the mean
// and the largest CPU time of a query (ms).
void BM_Query(benchmark::State& state, std::string name) {
  const Network& n = network(name, static_cast<std::size_t>(state.range(0)));
  double feasible = 0.0;
  double straight = 0.0;
  double nodes = 0.0;
  double worst = 0.0;
  double total = 0.0;
  double queries = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [s, t] = n.pairs[i++ % n.pairs.size()];
    global::QueryStats stats;
    const double c0 = cpu_seconds();
    const PlanResult r = n.net->query(s, t, &stats);
    const double dt = cpu_seconds() - c0;
    benchmark::DoNotOptimize(r.length);
    feasible += r.feasible() ? 1.0 : 0.0;
    straight += stats.straight ? 1.0 : 0.0;
    nodes += static_cast<double>(stats.nodes_generated);
    worst = std::max(worst, dt);
    total += dt;
    queries += 1.0;
  }
  state.counters["feasible_pct"] = 100.0 * feasible / queries;
  state.counters["straight_pct"] = 100.0 * straight / queries;
  state.counters["nodes"] = nodes / queries;
  state.counters["mean_ms"] = 1e3 * total / queries;
  state.counters["max_ms"] = 1e3 * worst;
}

// global and visibility side by side on the same instances (L stations, generate_instance,
// feasible and infeasible alike): one plan() each, preprocessing included for global.
const std::vector<Scenario>& side_by_side(const std::string& name, std::size_t stations) {
  static std::map<std::pair<std::string, std::size_t>, std::vector<Scenario>> cache;
  auto& list = cache[{name, stations}];
  for (std::uint64_t i = 0; list.size() < 8; ++i) list.push_back(generate_instance(layout(name, stations), instance_seed(kQuerySeed, i)));
  return list;
}

template <typename MakePlanner>
void plan_run(benchmark::State& state, const std::string& name, MakePlanner make) {
  const auto& list = side_by_side(name, static_cast<std::size_t>(state.range(0)));
  double length = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    auto planner = make();
    const PlanResult r = planner.plan(list[i++ % list.size()]);
    length += r.feasible() ? r.length : 0.0;
  }
  state.counters["length_sum_km"] = length / 1000.0;  // equal for both methods: same optima
}

// global's query alone on the same instances, each network preprocessed beforehand: the
// ratio to BM_PlanVisibility is what a many-query user gains.
void BM_QueryGlobalSideBySide(benchmark::State& state, std::string name) {
  const auto& list = side_by_side(name, static_cast<std::size_t>(state.range(0)));
  std::vector<std::unique_ptr<global::GlobalNetwork>> nets;
  for (const Scenario& sc : list) nets.push_back(std::make_unique<global::GlobalNetwork>(sc));
  double length = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % list.size();
    const PlanResult r = nets[k]->query(list[k].start, list[k].goal);
    length += r.feasible() ? r.length : 0.0;
  }
  state.counters["length_sum_km"] = length / 1000.0;
}

void BM_PlanGlobal(benchmark::State& state, std::string name) {
  plan_run(state, name, [] { return global::GlobalPlanner(); });
}
void BM_PlanVisibility(benchmark::State& state, std::string name) {
  plan_run(state, name, [] { return visibility::VisibilityPlanner(); });
}

}  // namespace

#define CELLFLY_SIDE_BY_SIDE(tag)                                                                      \
  BENCHMARK_CAPTURE(BM_PlanVisibility, tag, #tag)->Arg(1000)->Iterations(16)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_PlanGlobal, tag, #tag)->Arg(1000)->Iterations(16)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(BM_QueryGlobalSideBySide, tag, #tag)->Arg(1000)->Iterations(800)->Unit(benchmark::kMicrosecond);
CELLFLY_SIDE_BY_SIDE(hex800)
CELLFLY_SIDE_BY_SIDE(hex1000)
CELLFLY_SIDE_BY_SIDE(uniform)

#define CELLFLY_LAYOUT_BENCHMARKS(tag)                                                          \
  BENCHMARK_CAPTURE(BM_Preprocess, tag, #tag)->Arg(1000)->Arg(10000)->Arg(100000)->Iterations(3) \
      ->Unit(benchmark::kMillisecond);                                                          \
  BENCHMARK_CAPTURE(BM_Query, tag, #tag)->Arg(1000)->Arg(10000)->Arg(100000)->Iterations(200)    \
      ->Unit(benchmark::kMillisecond);
CELLFLY_LAYOUT_BENCHMARKS(hex600)
CELLFLY_LAYOUT_BENCHMARKS(hex800)
CELLFLY_LAYOUT_BENCHMARKS(hex1000)
CELLFLY_LAYOUT_BENCHMARKS(uniform)
BENCHMARK_MAIN();
