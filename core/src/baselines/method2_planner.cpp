#include "cellfly/core/baselines/method2_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/circle_intersection.hpp"
#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::core::baselines {

std::vector<double> dyadic_parameters(int q) {
  std::vector<double> out;
  const auto want = static_cast<std::size_t>(std::max(q, 0));
  for (double first : {0.5, 0.0, 1.0}) {
    if (out.size() < want) out.push_back(first);
  }
  for (double denom = 4.0; out.size() < want; denom *= 2.0) {
    for (double k = 1.0; k < denom && out.size() < want; k += 2.0) out.push_back(k / denom);
  }
  return out;
}

std::vector<Vec2> quantise_lens(const Disk& a, const Disk& b, int q) {
  const geometry::CircleIntersection x = geometry::intersect_circles(a, b);
  if (x.count == 1) return {x.points[0]};
  if (x.count != 2) return {};
  std::vector<Vec2> out;
  for (double s : dyadic_parameters(q)) out.push_back(x.points[0] + s * (x.points[1] - x.points[0]));
  return out;
}

Method2Planner::Method2Planner(Method2Options options) : options_(options) {
  if (options_.quantisation < 1) {
    throw std::invalid_argument("method2: the quantisation Q must be at least 1, got " +
                                std::to_string(options_.quantisation));
  }
}

namespace {

constexpr std::size_t kStart = 0;
constexpr std::size_t kGoal = 1;

struct Graph {
  std::vector<Vec2> points;                       // start, goal, quantised lens points
  std::vector<std::vector<int>> point_disks;      // sorted disks containing each point
  std::vector<std::vector<std::size_t>> members;  // points in each disk

  [[nodiscard]] std::vector<int> common(std::size_t a, std::size_t b) const {
    std::vector<int> out;
    std::set_intersection(point_disks[a].begin(), point_disks[a].end(), point_disks[b].begin(), point_disks[b].end(),
                          std::back_inserter(out));
    return out;
  }
};

std::vector<std::size_t> shortest_path(const Graph& g) {
  const std::size_t n = g.points.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<std::size_t> prev(n, n);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[kStart] = 0.0;
  open.push({0.0, kStart});
  while (!open.empty()) {
    const auto [d, x] = open.top();
    open.pop();
    if (d > dist[x]) continue;
    if (x == kGoal) break;
    for (int m : g.point_disks[x]) {
      for (std::size_t y : g.members[static_cast<std::size_t>(m)]) {
        const double candidate = d + (g.points[y] - g.points[x]).norm();
        if (candidate < dist[y]) {
          dist[y] = candidate;
          prev[y] = x;
          open.push({candidate, y});
        }
      }
    }
  }
  std::vector<std::size_t> path;
  if (dist[kGoal] == inf) return path;
  for (std::size_t x = kGoal; x != n; x = prev[x]) path.push_back(x);
  return {path.rbegin(), path.rend()};
}

double power(const Scenario& sc, int k, const Vec2& x) {
  const Station& s = sc.stations[static_cast<std::size_t>(k)];
  return (x - s.position).squaredNorm() - s.radius * s.radius;
}

// The path's association: consecutive edges that share a disk are one leg (a shortest path
// never bends inside a disk, so only collinear ties are joined); each leg is served by the
// station of least power distance at its middle among the disks containing it; a station
// served twice keeps one leg, a chord of its disk.
void associate(const Scenario& sc, const Graph& g, const std::vector<std::size_t>& path, std::vector<int>& sequence,
               std::vector<Vec2>& points) {
  std::vector<std::size_t> kept{path.front()};
  std::vector<std::vector<int>> legs;  // disks containing each kept leg
  for (std::size_t k = 1; k < path.size(); ++k) {
    std::vector<int> disks = g.common(kept.back(), path[k]);
    if (!legs.empty()) {
      std::vector<int> shared;
      std::set_intersection(legs.back().begin(), legs.back().end(), disks.begin(), disks.end(),
                            std::back_inserter(shared));
      if (!shared.empty()) {
        kept.pop_back();
        legs.pop_back();
        disks = g.common(kept.back(), path[k]);
      }
    }
    kept.push_back(path[k]);
    legs.push_back(std::move(disks));
  }
  sequence.clear();
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const Vec2 mid = 0.5 * (g.points[kept[k]] + g.points[kept[k + 1]]);
    int best = legs[k].front();
    for (int m : legs[k]) {
      if (power(sc, m, mid) < power(sc, best, mid)) best = m;
    }
    sequence.push_back(best);
  }
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    for (std::size_t j = sequence.size(); j-- > i + 1;) {
      if (sequence[j] != sequence[i]) continue;
      sequence.erase(sequence.begin() + static_cast<std::ptrdiff_t>(i + 1),
                     sequence.begin() + static_cast<std::ptrdiff_t>(j + 1));
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i + 1), kept.begin() + static_cast<std::ptrdiff_t>(j + 1));
      break;
    }
  }
  points.clear();
  for (std::size_t x : kept) points.push_back(g.points[x]);
}

}  // namespace

PlanResult Method2Planner::plan(const Scenario& scenario) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = {};
  const AssociationGraph association(scenario);
  const PlanStatus status = association.feasibility();
  PlanResult result = infeasible_result(status, name());
  if (status == PlanStatus::Planned) {
    const auto q = static_cast<std::size_t>(options_.quantisation);
    std::size_t lenses = 0;
    for (std::size_t i = 0; i < association.size(); ++i) {
      for (int j : association.neighbours(static_cast<int>(i))) lenses += static_cast<std::size_t>(j) > i ? 1 : 0;
    }
    if (lenses > options_.max_points / q) {
      throw LimitError("method2: " + std::to_string(lenses) + " lenses x Q = " + std::to_string(q) +
                       " points exceed the limit of " + std::to_string(options_.max_points) + "; lower --q");
    }
    Graph g;
    g.points = {scenario.start, scenario.goal};
    g.points.reserve(2 + lenses * q);
    for (std::size_t i = 0; i < association.size(); ++i) {
      for (int j : association.neighbours(static_cast<int>(i))) {
        if (static_cast<std::size_t>(j) <= i) continue;
        for (const Vec2& p :
             quantise_lens(scenario.disk(i), scenario.disk(static_cast<std::size_t>(j)), options_.quantisation))
          g.points.push_back(p);
      }
    }
    const geometry::DiskIndex index(scenario.disks());
    g.point_disks.resize(g.points.size());
    std::vector<std::size_t> count(scenario.stations.size(), 0);
    for (std::size_t x = 0; x < g.points.size(); ++x) {
      for (int m : index.cell_disks(g.points[x])) {
        if (index.disk(static_cast<std::size_t>(m)).contains(g.points[x])) g.point_disks[x].push_back(m);
      }
      std::sort(g.point_disks[x].begin(), g.point_disks[x].end());
      for (int m : g.point_disks[x]) ++count[static_cast<std::size_t>(m)];
    }
    stats_.points = g.points.size() - 2;
    for (std::size_t c : count) stats_.edges += c * c;
    if (stats_.edges > options_.max_edges) {
      throw LimitError("method2: the graph would have " + std::to_string(stats_.edges) +
                       " edges (L = " + std::to_string(scenario.stations.size()) + ", Q = " + std::to_string(q) +
                       "), more than the limit of " + std::to_string(options_.max_edges) + "; lower --q");
    }
    g.members.resize(scenario.stations.size());
    for (std::size_t m = 0; m < count.size(); ++m) g.members[m].reserve(count[m]);
    for (std::size_t x = 0; x < g.points.size(); ++x) {
      for (int m : g.point_disks[x]) g.members[static_cast<std::size_t>(m)].push_back(x);
    }
    const std::vector<std::size_t> path = shortest_path(g);
    if (path.empty()) {
      result = infeasible_result(PlanStatus::Disconnected, name());
    } else {
      std::vector<int> sequence;
      std::vector<Vec2> points;
      associate(scenario, g, path, sequence, points);
      fill_path(result, scenario, sequence, points);
      result.stats.sequences_evaluated = 1;
    }
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::baselines
