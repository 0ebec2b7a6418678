#include "cellfly/core/baselines/method1_planner.hpp"

#include <chrono>
#include <limits>
#include <queue>

#include "cellfly/core/path_result.hpp"

namespace cellfly::core::baselines {

std::vector<int> method1_sequence(const Scenario& sc, const AssociationGraph& graph) {
  const std::size_t l = sc.stations.size();
  const std::size_t u0 = l;
  const std::size_t uf = l + 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(l + 2, inf);
  std::vector<std::size_t> prev(l + 2, l + 2);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto relax = [&](std::size_t from, std::size_t to, double w) {
    if (dist[from] + w < dist[to]) {
      dist[to] = dist[from] + w;
      prev[to] = from;
      open.push({dist[to], to});
    }
  };
  dist[u0] = 0.0;
  open.push({0.0, u0});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v]) continue;
    if (v == uf) break;
    if (v == u0) {
      for (int s : graph.start_stations())
        relax(v, static_cast<std::size_t>(s), (sc.stations[static_cast<std::size_t>(s)].position - sc.start).norm());
      continue;
    }
    const Vec2& g = sc.stations[v].position;
    if (graph.covers_goal(static_cast<int>(v))) relax(v, uf, (sc.goal - g).norm());
    for (int w : graph.neighbours(static_cast<int>(v)))
      relax(v, static_cast<std::size_t>(w), (sc.stations[static_cast<std::size_t>(w)].position - g).norm());
  }
  std::vector<int> sequence;
  if (dist[uf] == inf) return sequence;
  for (std::size_t v = prev[uf]; v != u0; v = prev[v]) sequence.push_back(static_cast<int>(v));
  return {sequence.rbegin(), sequence.rend()};
}

PlanResult Method1Planner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  const AssociationGraph graph(scenario);
  const PlanStatus status = graph.feasibility();
  PlanResult result = infeasible_result(status, name());
  if (status == PlanStatus::Planned) {
    const std::vector<int> sequence = method1_sequence(scenario, graph);
    const sequence_exact::SequenceOptimum best =
        sequence_exact::solve_sequence_exactly(make_sequence_problem(scenario, sequence), options_.exact);
    fill_path(result, scenario, sequence, best.points);
    result.stats.sequences_evaluated = 1;
    result.stats.converged = best.certified;
    result.stats.iterations = best.newton_steps;
    result.stats.total_iterations = best.newton_steps;
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::baselines
