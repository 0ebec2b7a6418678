#include "cellfly/core/infeasibility_diagnosis.hpp"

#include <algorithm>
#include <limits>
#include <memory>

#include "cellfly/geometry/apollonius_neighbours.hpp"
#include "cellfly/geometry/disjoint_sets.hpp"

namespace cellfly::core {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double gap_distance(const Station& a, const Station& b) {
  return std::max(0.0, (a.position - b.position).norm() - a.radius - b.radius);
}

NearestCoverage nearest_coverage(const Scenario& sc, Vec2 p) {
  NearestCoverage best;
  double best_signed = kInfinity;
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    const Station& s = sc.stations[i];
    const double signed_distance = (p - s.position).norm() - s.radius;
    if (signed_distance < best_signed) {
      best_signed = signed_distance;
      best.station = static_cast<int>(i);
    }
  }
  const Station& s = sc.stations[static_cast<std::size_t>(best.station)];
  const Vec2 away = p - s.position;
  best.distance = std::max(0.0, best_signed);
  best.point = away.norm() > 0.0 ? Vec2(s.position + s.radius * away.normalized()) : p;
  return best;
}

// A station whose disk holds p (the nearest by signed distance, so a point on an edge counts).
int covering_station(const Scenario& sc, Vec2 p) { return nearest_coverage(sc, p).station; }

}  // namespace

CoverageGap coverage_gap(const Scenario& sc, int i, int j) {
  const Station& a = sc.stations[static_cast<std::size_t>(i)];
  const Station& b = sc.stations[static_cast<std::size_t>(j)];
  CoverageGap g{i, j, gap_distance(a, b), a.position, b.position};
  const Vec2 between = b.position - a.position;
  if (between.norm() > 0.0) {
    const Vec2 u = between.normalized();
    g.from_point = a.position + a.radius * u;
    g.to_point = b.position - b.radius * u;
    if (g.distance == 0.0) g.from_point = g.to_point = 0.5 * (g.from_point + g.to_point);
  }
  return g;
}

CoverageGapTree::CoverageGapTree(const Scenario& sc) : scenario_(&sc), parent_(sc.stations.size(), -1) {
  // Kruskal's algorithm over the Apollonius neighbours, which hold a minimum spanning tree of
  // the complete graph of gaps (docs/math.md section 10).
  const std::size_t n = sc.stations.size();
  std::vector<geometry::Disk> disks;
  disks.reserve(n);
  for (const Station& s : sc.stations) disks.push_back({s.position, s.radius});
  struct Edge {
    double gap;
    int a, b;
  };
  std::vector<Edge> edges;
  for (const auto& [a, b] : geometry::apollonius_neighbours(disks))
    edges.push_back(
        {gap_distance(sc.stations[static_cast<std::size_t>(a)], sc.stations[static_cast<std::size_t>(b)]), a, b});
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.gap < y.gap; });
  geometry::DisjointSets joined(n);
  std::vector<std::vector<int>> adjacent(n);
  for (const Edge& e : edges) {
    if (joined.find(e.a) == joined.find(e.b)) continue;
    joined.join_into(e.a, e.b);
    adjacent[static_cast<std::size_t>(e.a)].push_back(e.b);
    adjacent[static_cast<std::size_t>(e.b)].push_back(e.a);
  }
  // Each tree of the forest (one tree: the neighbours connect every disk) rooted at its first station.
  std::vector<char> seen(n, 0);
  std::vector<int> stack;
  for (std::size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = 1;
    stack.push_back(static_cast<int>(root));
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (const int v : adjacent[static_cast<std::size_t>(u)]) {
        if (seen[static_cast<std::size_t>(v)]) continue;
        seen[static_cast<std::size_t>(v)] = 1;
        parent_[static_cast<std::size_t>(v)] = u;
        stack.push_back(v);
      }
    }
  }
}

std::vector<CoverageGap> CoverageGapTree::path_gaps(int a, int b) const {
  // Both stations' paths to the root; the tree path is a's up to their first common station,
  // then b's back down.
  std::vector<int> up_a{a};
  std::vector<int> up_b{b};
  for (int k = a; parent_[static_cast<std::size_t>(k)] >= 0;) up_a.push_back(k = parent_[static_cast<std::size_t>(k)]);
  for (int k = b; parent_[static_cast<std::size_t>(k)] >= 0;) up_b.push_back(k = parent_[static_cast<std::size_t>(k)]);
  while (up_a.size() >= 2 && up_b.size() >= 2 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
    up_a.pop_back();
    up_b.pop_back();
  }
  std::vector<int> path = up_a;
  for (std::size_t k = up_b.size() - 1; k-- > 0;) path.push_back(up_b[k]);
  std::vector<CoverageGap> out;
  for (std::size_t k = 1; k < path.size(); ++k) out.push_back(coverage_gap(*scenario_, path[k - 1], path[k]));
  return out;
}

InfeasibilityDiagnosis diagnose_infeasible(const Scenario& sc, Vec2 start, Vec2 goal, PlanStatus status,
                                           const CoverageGapTree* tree) {
  InfeasibilityDiagnosis d;
  if (status == PlanStatus::Planned || sc.stations.empty()) return d;
  if (status == PlanStatus::StartUncovered || status == PlanStatus::GoalUncovered) {
    const NearestCoverage s = nearest_coverage(sc, start);
    const NearestCoverage g = nearest_coverage(sc, goal);
    if (status == PlanStatus::StartUncovered || s.distance > 0.0) d.start = s;
    if (status == PlanStatus::GoalUncovered || g.distance > 0.0) d.goal = g;
    return d;
  }
  std::unique_ptr<CoverageGapTree> own;
  if (tree == nullptr) {
    own = std::make_unique<CoverageGapTree>(sc);
    tree = own.get();
  }
  const std::vector<CoverageGap> path = tree->path_gaps(covering_station(sc, start), covering_station(sc, goal));
  if (path.empty()) {
    d.note = "start and goal are in one station's disk";
    return d;
  }
  for (const CoverageGap& g : path) {
    if (g.distance > 0.0) d.outages.push_back(g);
  }
  // All gaps zero: disks that touch in doubles but not in the planner's exact test.
  d.bottleneck = *std::max_element(path.begin(), path.end(),
                                   [](const CoverageGap& x, const CoverageGap& y) { return x.distance < y.distance; });
  return d;
}

}  // namespace cellfly::core
