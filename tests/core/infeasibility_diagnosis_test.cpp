#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/infeasibility_diagnosis.hpp"
#include "cellfly/core/io/diagnosis_output.hpp"
#include "cellfly/core/planner_registry.hpp"

namespace cellfly::core {
namespace {

Scenario with_radii(const std::vector<Vec2>& centres, const std::vector<double>& radii, Vec2 start, Vec2 goal) {
  Scenario sc = make_scenario(centres, 1.0, start, goal);
  for (std::size_t i = 0; i < radii.size(); ++i) sc.stations[i].radius = radii[i];
  return sc;
}

InfeasibilityDiagnosis diagnose(const Scenario& sc) {
  const PlanResult r = make_planner("visibility", {})->plan(sc);
  return diagnose_infeasible(sc, sc.start, sc.goal, r.status);
}

TEST(InfeasibilityDiagnosis, NearestCoverageOfAnUncoveredStart) {
  // Disks (0, 0) r 1 and (10, 0) r 2; the start (5, 0) is 4 m from the first, 3 m from the second.
  const Scenario sc = with_radii({{0, 0}, {10, 0}}, {1, 2}, {5, 0}, {10, 0});
  const InfeasibilityDiagnosis d = diagnose(sc);
  ASSERT_TRUE(d.start.has_value());
  EXPECT_EQ(d.start->station, 1);
  EXPECT_DOUBLE_EQ(d.start->distance, 3.0);
  EXPECT_EQ(d.start->point, Vec2(8.0, 0.0));
  EXPECT_FALSE(d.goal.has_value());
  EXPECT_FALSE(d.bottleneck.has_value());
}

TEST(InfeasibilityDiagnosis, BothEndsUncovered) {
  const Scenario sc = with_radii({{0, 0}, {10, 0}}, {1, 2}, {0, 5}, {10, -5});
  const InfeasibilityDiagnosis d = diagnose(sc);
  ASSERT_TRUE(d.start && d.goal);
  EXPECT_EQ(d.start->station, 0);
  EXPECT_DOUBLE_EQ(d.start->distance, 4.0);
  EXPECT_EQ(d.start->point, Vec2(0.0, 1.0));
  EXPECT_EQ(d.goal->station, 1);
  EXPECT_DOUBLE_EQ(d.goal->distance, 3.0);
  EXPECT_EQ(d.goal->point, Vec2(10.0, -2.0));
  EXPECT_EQ(diagnosis_text(d, sc),
            "start uncovered: 4.0 m from the coverage of g0 (nearest covered point (0, 1))\n"
            "goal uncovered: 3.0 m from the coverage of g1 (nearest covered point (10, -2))\n");
}

TEST(InfeasibilityDiagnosis, BottleneckHopsThroughAnotherComponent) {
  // A (0, 0) and B (5, 0) are 3 m apart (unit disks); via C (2.5, 3) each hop is
  // sqrt(2.5^2 + 3^2) - 2 = sqrt(15.25) - 2 = 1.9051248 m: the least largest outage.
  const Scenario sc = with_radii({{0, 0}, {5, 0}, {2.5, 3}}, {1, 1, 1}, {0, 0}, {5, 0});
  const InfeasibilityDiagnosis d = diagnose(sc);
  ASSERT_TRUE(d.bottleneck.has_value());
  EXPECT_NEAR(d.bottleneck->distance, std::sqrt(15.25) - 2.0, 1e-12);
  ASSERT_EQ(d.outages.size(), 2u);
  EXPECT_EQ(d.outages[0].from, 0);
  EXPECT_EQ(d.outages[0].to, 2);
  EXPECT_EQ(d.outages[1].from, 2);
  EXPECT_EQ(d.outages[1].to, 1);
  const Vec2 u = Vec2(2.5, 3.0) / std::sqrt(15.25);
  EXPECT_LT((d.outages[0].from_point - u).norm(), 1e-12);
  EXPECT_LT((d.outages[0].to_point - (Vec2(2.5, 3.0) - u)).norm(), 1e-12);
  EXPECT_FALSE(d.start || d.goal);
}

TEST(InfeasibilityDiagnosis, DirectGapWhenItIsTheLeast) {
  // A (0, 0), B (4, 0): 2 m apart; C (2, 5) is sqrt(29) - 2 = 3.385 m from each.
  const Scenario sc = with_radii({{0, 0}, {4, 0}, {2, 5}}, {1, 1, 1}, {0, 0}, {4, 0});
  const InfeasibilityDiagnosis d = diagnose(sc);
  ASSERT_TRUE(d.bottleneck.has_value());
  EXPECT_DOUBLE_EQ(d.bottleneck->distance, 2.0);
  EXPECT_EQ(d.bottleneck->from_point, Vec2(1.0, 0.0));
  EXPECT_EQ(d.bottleneck->to_point, Vec2(3.0, 0.0));
  EXPECT_EQ(d.outages.size(), 1u);
  EXPECT_EQ(
      diagnosis_text(d, sc),
      "least outage to connect start and goal: 2.0 m, between g0 at (1, 0) and g1 at (3, 0) (1 gap on the way)\n");
}

TEST(InfeasibilityDiagnosis, OverlappingDisksFormOneComponent) {
  // {g0, g1} and {g2, g3} overlap within; g1 (1.5, 0) to g2 (6, 0) is 6 - 1.5 - 2 = 2.5 m.
  const Scenario sc = with_radii({{0, 0}, {1.5, 0}, {6, 0}, {7.5, 0}}, {1, 1, 1, 1}, {0, 0}, {7.5, 0});
  const InfeasibilityDiagnosis d = diagnose(sc);
  ASSERT_TRUE(d.bottleneck.has_value());
  EXPECT_DOUBLE_EQ(d.bottleneck->distance, 2.5);
  EXPECT_EQ(d.bottleneck->from, 1);
  EXPECT_EQ(d.bottleneck->to, 2);
  EXPECT_EQ(d.bottleneck->from_point, Vec2(2.5, 0.0));
  EXPECT_EQ(d.bottleneck->to_point, Vec2(5.0, 0.0));
  ASSERT_EQ(d.outages.size(), 1u);
  const nlohmann::json j = diagnosis_to_json(d, sc);
  EXPECT_EQ(j["bottleneck"]["from"], "g1");
  EXPECT_EQ(j["bottleneck"]["to"], "g2");
  EXPECT_EQ(j["bottleneck"]["distance"].get<double>(), 2.5);
  EXPECT_EQ(j["bottleneck"]["from_point"], nlohmann::json::array({2.5, 0.0}));
  EXPECT_TRUE(j["start"].is_null());
  EXPECT_EQ(j["outages"].size(), 1u);
}

TEST(InfeasibilityDiagnosis, FeasiblePlansHaveNone) {
  const Scenario sc = with_radii({{0, 0}, {1.5, 0}}, {1, 1}, {0, 0}, {1.5, 0});
  const InfeasibilityDiagnosis d = diagnose(sc);
  EXPECT_FALSE(d.start || d.goal || d.bottleneck);
  EXPECT_EQ(diagnosis_text(d, sc), "");
}

// Brute force: the least threshold t at which the disks with gaps <= t join start and goal.
double brute_force_bottleneck(const Scenario& sc, int a, int b) {
  const std::size_t n = sc.stations.size();
  std::vector<double> thresholds{0.0};
  auto gap = [&](std::size_t i, std::size_t j) {
    if (i > j) std::swap(i, j);  // the same rounding both ways
    const Vec2 d = sc.stations[i].position - sc.stations[j].position;
    return std::max(0.0, std::hypot(d.x(), d.y()) - sc.stations[i].radius - sc.stations[j].radius);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) thresholds.push_back(gap(i, j));
  }
  std::sort(thresholds.begin(), thresholds.end());
  for (const double t : thresholds) {
    std::vector<std::size_t> label(n);
    std::iota(label.begin(), label.end(), 0);
    for (bool changed = true; changed;) {  // propagate the least label over edges <= t
      changed = false;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
          if (i != j && gap(i, j) <= t && label[j] < label[i]) {
            label[i] = label[j];
            changed = true;
          }
        }
      }
    }
    if (label[static_cast<std::size_t>(a)] == label[static_cast<std::size_t>(b)]) return t;
  }
  return -1.0;
}

TEST(InfeasibilityDiagnosis, BottleneckAgreesWithBruteForceOnRandomMaps) {
  Rng rng(20261220);
  int disconnected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng.uniform() * 11);
    std::vector<Vec2> centres;
    std::vector<double> radii;
    for (int i = 0; i < n; ++i) {
      centres.emplace_back(rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0));
      radii.push_back(rng.uniform(0.5, 3.0));
    }
    const Scenario sc = with_radii(centres, radii, centres[0], centres[static_cast<std::size_t>(n - 1)]);
    const PlanResult r = make_planner("visibility", {})->plan(sc);
    if (r.status != PlanStatus::Disconnected) continue;
    ++disconnected;
    const InfeasibilityDiagnosis d = diagnose_infeasible(sc, sc.start, sc.goal, r.status);
    ASSERT_TRUE(d.bottleneck.has_value());
    // The covering stations of start and goal may be others than 0 and n - 1, but they are in
    // the same components, so the brute force between 0 and n - 1 is the same number.
    EXPECT_NEAR(d.bottleneck->distance, brute_force_bottleneck(sc, 0, n - 1), 1e-12) << "trial " << trial;
    EXPECT_GT(d.bottleneck->distance, 0.0);
    for (const CoverageGap& g : d.outages) {
      EXPECT_LE(g.distance, d.bottleneck->distance);
      EXPECT_NEAR((g.to_point - g.from_point).norm(), g.distance, 1e-12);
      EXPECT_NEAR((g.from_point - sc.stations[static_cast<std::size_t>(g.from)].position).norm(),
                  sc.stations[static_cast<std::size_t>(g.from)].radius, 1e-12);
    }
    // The outages chain from the start's component to the goal's: consecutive gaps are joined
    // by overlapping disks, which the brute force at threshold 0 confirms.
    for (std::size_t k = 1; k < d.outages.size(); ++k) {
      EXPECT_EQ(brute_force_bottleneck(sc, d.outages[k - 1].to, d.outages[k].from), 0.0);
    }
  }
  EXPECT_GT(disconnected, 50);  // the maps must exercise the disconnected case
}

// The quadratic reference the diagnosis used before: Prim's algorithm over every pair, then the
// tree path between the two stations.
std::vector<CoverageGap> prim_path_gaps(const Scenario& sc, int a, int b) {
  const std::size_t n = sc.stations.size();
  auto gap = [&](std::size_t i, std::size_t j) {
    return std::max(0.0, (sc.stations[i].position - sc.stations[j].position).norm() - sc.stations[i].radius -
                             sc.stations[j].radius);
  };
  std::vector<int> parent(n, -1);
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<char> in_tree(n, 0);
  std::size_t next = 0;
  for (std::size_t added = 0; added < n; ++added) {
    const std::size_t u = next;
    in_tree[u] = 1;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < n; ++v) {
      if (in_tree[v]) continue;
      if (gap(u, v) < cost[v]) {
        cost[v] = gap(u, v);
        parent[v] = static_cast<int>(u);
      }
      if (cost[v] < best) {
        best = cost[v];
        next = v;
      }
    }
  }
  auto up = [&](int k) {
    std::vector<int> chain{k};
    while (parent[static_cast<std::size_t>(chain.back())] >= 0)
      chain.push_back(parent[static_cast<std::size_t>(chain.back())]);
    return chain;
  };
  std::vector<int> up_a = up(a);
  std::vector<int> up_b = up(b);
  while (up_a.size() >= 2 && up_b.size() >= 2 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
    up_a.pop_back();
    up_b.pop_back();
  }
  std::vector<int> path = up_a;
  for (std::size_t k = up_b.size() - 1; k-- > 0;) path.push_back(up_b[k]);
  std::vector<CoverageGap> out;
  for (std::size_t k = 1; k < path.size(); ++k) out.push_back(coverage_gap(sc, path[k - 1], path[k]));
  return out;
}

// The station whose disk holds p by the least signed distance, as the diagnosis picks it.
int covering(const Scenario& sc, Vec2 p) {
  int best = 0;
  for (std::size_t i = 1; i < sc.stations.size(); ++i) {
    if ((p - sc.stations[i].position).norm() - sc.stations[i].radius <
        (p - sc.stations[static_cast<std::size_t>(best)].position).norm() -
            sc.stations[static_cast<std::size_t>(best)].radius)
      best = static_cast<int>(i);
  }
  return best;
}

TEST(InfeasibilityDiagnosis, AgreesWithTheQuadraticTreeOnSeededNetworks) {
  // Disks of radius 0.5-3, one per 16 m^2 on average (below the density where they percolate:
  // many components), some inside others; start and goal at the centres of two random stations.
  int compared = 0;
  for (const int n : {40, 300, 2000}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Rng rng(seed * 7919 + static_cast<std::uint64_t>(n));
      const double side = 4.0 * std::sqrt(static_cast<double>(n));
      std::vector<Vec2> centres;
      std::vector<double> radii;
      for (int i = 0; i < n; ++i) {
        centres.emplace_back(rng.uniform(0.0, side), rng.uniform(0.0, side));
        radii.push_back(rng.uniform(0.5, 3.0));
      }
      const auto s = static_cast<std::size_t>(rng.uniform() * n);
      const auto g = static_cast<std::size_t>(rng.uniform() * n);
      const Scenario sc = with_radii(centres, radii, centres[s], centres[g]);
      const std::vector<CoverageGap> want = prim_path_gaps(sc, covering(sc, sc.start), covering(sc, sc.goal));
      const bool apart = std::any_of(want.begin(), want.end(), [](const CoverageGap& x) { return x.distance > 0.0; });
      if (!apart) continue;
      ++compared;
      const InfeasibilityDiagnosis d = diagnose_infeasible(sc, sc.start, sc.goal, PlanStatus::Disconnected);
      ASSERT_TRUE(d.bottleneck.has_value()) << "n " << n << " seed " << seed;
      std::vector<CoverageGap> want_outages;
      for (const CoverageGap& x : want) {
        if (x.distance > 0.0) want_outages.push_back(x);
      }
      ASSERT_EQ(d.outages.size(), want_outages.size()) << "n " << n << " seed " << seed;
      for (std::size_t k = 0; k < want_outages.size(); ++k) {
        EXPECT_EQ(d.outages[k].from, want_outages[k].from) << "n " << n << " seed " << seed << " gap " << k;
        EXPECT_EQ(d.outages[k].to, want_outages[k].to) << "n " << n << " seed " << seed << " gap " << k;
        EXPECT_EQ(d.outages[k].distance, want_outages[k].distance) << "n " << n << " seed " << seed << " gap " << k;
      }
      const CoverageGap& top = *std::max_element(
          want.begin(), want.end(), [](const CoverageGap& x, const CoverageGap& y) { return x.distance < y.distance; });
      EXPECT_EQ(d.bottleneck->distance, top.distance);
      EXPECT_EQ(d.bottleneck->from, top.from);
      EXPECT_EQ(d.bottleneck->to, top.to);
    }
  }
  EXPECT_GE(compared, 12);  // most draws put start and goal in different components
}

TEST(InfeasibilityDiagnosis, CollinearStationsChainTheirGaps) {
  // 50 unit disks 3 m apart on a line (a one-dimensional Apollonius graph): the only tree is
  // the chain, every gap 3 - 2 = 1 m, in order from the start's station to the goal's.
  std::vector<Vec2> centres;
  for (int i = 0; i < 50; ++i) centres.emplace_back(3.0 * i, 0.0);
  const Scenario sc = make_scenario(centres, 1.0, centres.front(), centres.back());
  const InfeasibilityDiagnosis d = diagnose_infeasible(sc, sc.start, sc.goal, PlanStatus::Disconnected);
  ASSERT_EQ(d.outages.size(), 49u);
  for (std::size_t k = 0; k < 49; ++k) {
    EXPECT_EQ(d.outages[k].from, static_cast<int>(k));
    EXPECT_EQ(d.outages[k].to, static_cast<int>(k + 1));
    EXPECT_EQ(d.outages[k].distance, 1.0);
  }
  ASSERT_TRUE(d.bottleneck.has_value());
  EXPECT_EQ(d.bottleneck->distance, 1.0);
}

TEST(InfeasibilityDiagnosis, DisksInsideOthersAndRepeatsJoinTheirHolder) {
  // B inside A, C a repeat of B, D apart: the gap is A's to D's, 12 - 5 - 2 = 5 m, from (5, 0)
  // to (10, 0); B's to D's would be 11 - 1 - 2 = 8 m.
  const Scenario sc = with_radii({{0, 0}, {1, 0}, {1, 0}, {12, 0}}, {5, 1, 1, 2}, {1, 0}, {12, 0});
  const InfeasibilityDiagnosis d = diagnose_infeasible(sc, sc.start, sc.goal, PlanStatus::Disconnected);
  ASSERT_TRUE(d.bottleneck.has_value());
  EXPECT_EQ(d.bottleneck->from, 0);
  EXPECT_EQ(d.bottleneck->to, 3);
  EXPECT_EQ(d.bottleneck->distance, 5.0);
  EXPECT_EQ(d.bottleneck->from_point, Vec2(5, 0));
  EXPECT_EQ(d.bottleneck->to_point, Vec2(10, 0));
  ASSERT_EQ(d.outages.size(), 1u);
}

TEST(InfeasibilityDiagnosis, RunsOnTwoHundredThousandStations) {
  // Two blocks of 100,000 overlapping disks (radius 0.6 on a unit grid jittered by up to
  // 0.01, 250 x 400 each), 3 m apart between facing columns (gaps >= 2.98 - 1.2 = 1.78 m), and
  // one larger disk (radius 1.1) in the east block's first column at row 123, which sets the
  // least gap, to its west neighbour: 3 +- 0.02 - 0.6 - 1.1, within 1.28-1.3201 m (to the
  // diagonal neighbours at least sqrt(2.98^2 + 0.98^2) - 1.7 = 1.437 m).
  Rng rng(200000);
  std::vector<Vec2> centres;
  std::vector<double> radii;
  int west = -1;
  int east = -1;
  for (int block = 0; block < 2; ++block) {
    for (int col = 0; col < 250; ++col) {
      for (int row = 0; row < 400; ++row) {
        const double x = block == 0 ? col : 252.0 + col;
        centres.emplace_back(x + rng.uniform(-0.01, 0.01), row + rng.uniform(-0.01, 0.01));
        const bool big = block == 1 && col == 0 && row == 123;
        radii.push_back(big ? 1.1 : 0.6);
        if (big) east = static_cast<int>(centres.size()) - 1;
        if (block == 0 && col == 249 && row == 123) west = static_cast<int>(centres.size()) - 1;
      }
    }
  }
  const Scenario sc = with_radii(centres, radii, centres.front(), centres.back());
  const InfeasibilityDiagnosis d = diagnose_infeasible(sc, sc.start, sc.goal, PlanStatus::Disconnected);
  ASSERT_TRUE(d.bottleneck.has_value());
  ASSERT_EQ(d.outages.size(), 1u);
  EXPECT_EQ(d.bottleneck->from, west);
  EXPECT_EQ(d.bottleneck->to, east);
  EXPECT_EQ(d.bottleneck->distance, coverage_gap(sc, west, east).distance);
  EXPECT_GT(d.bottleneck->distance, 1.28);
  EXPECT_LT(d.bottleneck->distance, 1.3201);
}

}  // namespace
}  // namespace cellfly::core
