#include <gtest/gtest.h>

#include <algorithm>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/scenario.hpp"
#include "cellfly/geometry/disk.hpp"

namespace cellfly::core {
namespace {

bool joined(const AssociationGraph& g, int a, int b) {
  const std::vector<int>& n = g.neighbours(a);
  return std::find(n.begin(), n.end(), b) != n.end();
}

// Unit disks whose centres are 2 + 1.5e-9 apart overlap within the slack (reach 2 + 4e-9), and
// with centres at x = 1.9999999999 and 4.0000000014 they sit in grid cells 0 and 2 of a grid
// of cell size 2 R: the grid must still pair them.
TEST(AssociationGraph, PairsDisksThatOverlapWithinTheSlackAcrossCells) {
  const double xa = 1.9999999999;
  const double xb = xa + 2.0 + 1.5e-9;
  const Scenario sc = make_scenario({{xa, 0.0}, {xb, 0.0}, {xb + 2.0 + 1e-6, 0.0}}, 1.0, {xa, 0.0}, {xb, 0.0});
  ASSERT_TRUE(geometry::disks_overlap(sc.disk(0), sc.disk(1)));
  ASSERT_FALSE(geometry::disks_overlap(sc.disk(1), sc.disk(2)));  // 1e-6 apart: beyond the slack
  const AssociationGraph g(sc);
  EXPECT_TRUE(joined(g, 0, 1));
  EXPECT_TRUE(joined(g, 1, 0));
  EXPECT_FALSE(joined(g, 1, 2));
}

// The grid finds exactly the pairs that the pairwise test finds, on disks of mixed radii.
TEST(AssociationGraph, EqualsThePairwiseOverlapTest) {
  std::vector<Station> stations;
  for (int i = 0; i < 60; ++i) {
    const double r = 1.0 + (i % 7) * 0.5;
    // Centres on a line at gaps chosen near r_i + r_j: touching, a hair apart, overlapping.
    stations.push_back({"s" + std::to_string(i), {i * 2.25 + (i % 3) * 1e-10, (i % 5) * 0.75}, r});
  }
  Scenario sc;
  sc.stations = stations;
  const AssociationGraph g(sc);
  for (int a = 0; a < 60; ++a) {
    for (int b = 0; b < 60; ++b) {
      if (a == b) continue;
      EXPECT_EQ(joined(g, a, b), geometry::disks_overlap(sc.disk(a), sc.disk(b))) << a << " " << b;
    }
  }
}

}  // namespace
}  // namespace cellfly::core
