// Baselines and the reference exact method, side by side on the same instances.
//   build/tests/bench/bench_baselines --benchmark_min_time=0.5
// Each benchmark cycles through a fixed list of feasible seeded instances; counters report
// per-plan averages (corners, graph sizes) and, for the baselines, the mean relative excess
// of the length over the exact optimum (visibility) on those instances.
#include <benchmark/benchmark.h>

#include <map>
#include <utility>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/baselines/method1_planner.hpp"
#include "cellfly/core/baselines/method2_planner.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"

namespace {

using namespace cellfly::core;

constexpr std::uint64_t kCampaign = 20240611;
constexpr std::size_t kInstances = 16;

struct Instance {
  Scenario scenario;
  double optimum = 0.0;
};

// The paper's maps: L stations uniform in 3 km x 3 km, R = 500 m.
LayoutOptions paper_size(std::size_t stations) {
  LayoutOptions o;
  o.layout = Layout::Uniform;
  o.stations = stations;
  return o;
}

// Network scale: hexagonal sites, inter-site distance 800 m, 10% jitter, 5% missing, R = 500 m.
LayoutOptions network(std::size_t stations) {
  LayoutOptions o;
  o.layout = Layout::Hex;
  o.stations = stations;
  return o;
}

const std::vector<Instance>& instances(const LayoutOptions& o) {
  static std::map<std::pair<int, std::size_t>, std::vector<Instance>> cache;
  auto& list = cache[{static_cast<int>(o.layout), o.stations}];
  if (!list.empty()) return list;
  for (std::uint64_t i = 0; list.size() < kInstances && i < 100 * kInstances; ++i) {
    Scenario sc = generate_instance(o, instance_seed(kCampaign, i));
    visibility::VisibilityPlanner vis;
    const PlanResult best = vis.plan(sc);
    if (best.feasible()) list.push_back({std::move(sc), best.length});
  }
  return list;
}

void report_excess(benchmark::State& state, double excess_sum, double plans) {
  state.counters["excess_pct"] = 100.0 * excess_sum / plans;
}

void visibility_run(benchmark::State& state, LayoutOptions (*layout)(std::size_t),
                    visibility::VisibilityOptions options) {
  const auto& list = instances(layout(static_cast<std::size_t>(state.range(0))));
  double corners = 0.0;
  double tests = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    visibility::VisibilityPlanner planner(options);
    benchmark::DoNotOptimize(planner.plan(list[i++ % list.size()].scenario));
    corners += static_cast<double>(planner.last_stats().corners);
    tests += static_cast<double>(planner.last_stats().segment_tests);
    plans += 1.0;
  }
  state.counters["corners"] = corners / plans;
  state.counters["segment_tests"] = tests / plans;
}

void BM_Visibility(benchmark::State& state, LayoutOptions (*layout)(std::size_t)) { visibility_run(state, layout, {}); }

// The same graph searched by plain Dijkstra without the tangent pruning.
void BM_VisibilityPlain(benchmark::State& state, LayoutOptions (*layout)(std::size_t)) {
  visibility::VisibilityOptions o;
  o.goal_heuristic = false;
  o.tangent_pruning = false;
  visibility_run(state, layout, o);
}

void BM_Method1(benchmark::State& state) {
  const auto& list = instances(paper_size(static_cast<std::size_t>(state.range(0))));
  double excess = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Instance& inst = list[i++ % list.size()];
    baselines::Method1Planner planner;
    const PlanResult r = planner.plan(inst.scenario);
    excess += r.length / inst.optimum - 1.0;
    plans += 1.0;
  }
  report_excess(state, excess, plans);
}

void BM_Method2(benchmark::State& state) {
  const auto& list = instances(paper_size(static_cast<std::size_t>(state.range(0))));
  const int q = static_cast<int>(state.range(1));
  double excess = 0.0;
  double edges = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Instance& inst = list[i++ % list.size()];
    baselines::Method2Planner planner({.quantisation = q});
    const PlanResult r = planner.plan(inst.scenario);
    excess += r.length / inst.optimum - 1.0;
    edges += static_cast<double>(planner.last_stats().edges);
    plans += 1.0;
  }
  report_excess(state, excess, plans);
  state.counters["edges"] = edges / plans;
}

// The paper's own planner with branch and bound, on the instances it solves within a cap of
// 100,000 partial sequences ("capped" counts the others, left out of the timing).
paper::SequenceSearchOptions paper_options() {
  paper::SequenceSearchOptions o;
  o.max_expansions = 100000;
  return o;
}

void BM_Paper(benchmark::State& state) {
  static std::map<std::size_t, std::pair<std::vector<Instance>, int>> solvable;
  const auto stations = static_cast<std::size_t>(state.range(0));
  auto& [list, capped] = solvable[stations];
  if (list.empty() && capped == 0) {
    for (const Instance& inst : instances(paper_size(stations))) {
      try {
        paper::PaperPlanner(paper_options()).plan(inst.scenario);
        list.push_back(inst);
      } catch (const LimitError&) {
        ++capped;
      }
    }
  }
  if (list.empty()) {
    state.SkipWithError("every instance reached the enumeration cap");
    return;
  }
  double excess = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Instance& inst = list[i++ % list.size()];
    paper::PaperPlanner planner(paper_options());
    const PlanResult r = planner.plan(inst.scenario);
    excess += r.length / inst.optimum - 1.0;
    plans += 1.0;
  }
  report_excess(state, excess, plans);
  state.counters["capped"] = capped;
  state.counters["solved"] = static_cast<double>(list.size());
}

// Random association sequences (random simple walks from a start-covering to a
// goal-covering station) on paper-size instances with L = 5..24, a third with radii scaled
// by 0.6..1.4: the per-sequence solvers side by side.
std::vector<SequenceProblem> random_sequence_problems() {
  std::vector<SequenceProblem> out;
  for (std::uint64_t i = 0; out.size() < 2000; ++i) {
    const std::uint64_t seed = instance_seed(kCampaign + 1, i);
    Scenario sc = generate_instance(paper_size(5 + i % 20), seed);
    Rng rng(seed);
    if (i % 3 == 0) {
      for (Station& st : sc.stations) st.radius *= rng.uniform(0.6, 1.4);
    }
    const AssociationGraph g(sc);
    if (g.start_stations().empty() || g.goal_stations().empty()) continue;
    std::vector<int> seq{
        g.start_stations()[static_cast<std::size_t>(rng.uniform() * static_cast<double>(g.start_stations().size()))]};
    std::vector<char> used(sc.stations.size(), 0);
    used[static_cast<std::size_t>(seq.back())] = 1;
    while (seq.size() < 20 && !(g.covers_goal(seq.back()) && rng.uniform() < 0.4)) {
      std::vector<int> next;
      for (int w : g.neighbours(seq.back()))
        if (!used[static_cast<std::size_t>(w)]) next.push_back(w);
      if (next.empty()) break;
      seq.push_back(next[static_cast<std::size_t>(rng.uniform() * static_cast<double>(next.size()))]);
      used[static_cast<std::size_t>(seq.back())] = 1;
    }
    if (g.covers_goal(seq.back())) out.push_back(make_sequence_problem(sc, seq));
  }
  return out;
}

const std::vector<SequenceProblem>& sequence_problems() {
  static const std::vector<SequenceProblem> problems = random_sequence_problems();
  return problems;
}

void BM_SequenceExact(benchmark::State& state) {
  const auto& problems = sequence_problems();
  double certified = 0.0;
  double barrier = 0.0;
  double worst_gap = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = sequence_exact::solve_sequence_exactly(problems[i++ % problems.size()]);
    certified += r.certified ? 1.0 : 0.0;
    barrier += r.newton_steps > 0 ? 1.0 : 0.0;
    worst_gap = std::max(worst_gap, (r.length - r.lower_bound) / r.length);
    plans += 1.0;
  }
  state.counters["certified_pct"] = 100.0 * certified / plans;
  state.counters["barrier_pct"] = 100.0 * barrier / plans;
  state.counters["worst_gap"] = worst_gap;
}

// The paper's alternating iteration on the same sequences; "short_pct": how often it stops
// more than 1e-6 (relative) above the exact optimum of its sequence.
void BM_PaperIteration(benchmark::State& state) {
  const auto& problems = sequence_problems();
  static std::vector<double> exact;
  if (exact.empty()) {
    for (const SequenceProblem& p : problems) exact.push_back(sequence_exact::solve_sequence_exactly(p).length);
  }
  double short_count = 0.0;
  double worst = 0.0;
  double plans = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % problems.size();
    const double length = paper::alternate_handovers(problems[k]).length;
    short_count += length > exact[k] * (1.0 + 1e-6) ? 1.0 : 0.0;
    worst = std::max(worst, length / exact[k] - 1.0);
    plans += 1.0;
  }
  state.counters["short_pct"] = 100.0 * short_count / plans;
  state.counters["worst_excess_pct"] = 100.0 * worst;
}

BENCHMARK(BM_SequenceExact)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperIteration)->Iterations(2000)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_Visibility, network, network)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_VisibilityPlain, network, network)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Visibility, paper_size, paper_size)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Method1)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Method2)->Args({10, 8})->Args({20, 8})->Args({30, 8})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Method2)
    ->Args({20, 2})
    ->Args({20, 4})
    ->Args({20, 16})
    ->Args({20, 32})
    ->Args({20, 64})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Paper)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
