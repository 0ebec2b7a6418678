#include "cellfly/core/infeasibility_diagnosis.hpp"

#include <algorithm>
#include <limits>
#include <memory>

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
  const std::size_t n = sc.stations.size();
  std::vector<double> cost(n, kInfinity);
  std::vector<char> in_tree(n, 0);
  std::size_t next = 0;
  for (std::size_t added = 0; added < n; ++added) {
    const std::size_t u = next;
    in_tree[u] = 1;
    double best = kInfinity;
    for (std::size_t v = 0; v < n; ++v) {
      if (in_tree[v]) continue;
      const double w = gap_distance(sc.stations[u], sc.stations[v]);
      if (w < cost[v]) {
        cost[v] = w;
        parent_[v] = static_cast<int>(u);
      }
      if (cost[v] < best) {
        best = cost[v];
        next = v;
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
    if (sc.stations.size() > kMaxGapDiagnosisStations) {
      d.note = "the gap search is skipped above " + std::to_string(kMaxGapDiagnosisStations) + " stations";
      return d;
    }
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
