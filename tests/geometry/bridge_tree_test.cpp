#include "cellfly/geometry/bridge_tree.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace cellfly::geometry {
namespace {

ConvexMesh graph(std::size_t cells, const std::vector<std::pair<int, int>>& edges) {
  ConvexMesh mesh;
  for (const auto& [a, b] : edges) {
    Portal p;
    p.cell_a = a;
    p.cell_b = b;
    mesh.portals.push_back(p);
  }
  mesh.index_portals(cells);
  return mesh;
}

// Whether a and b stay connected without portal `skip` (breadth first).
bool connected_without(const ConvexMesh& mesh, int a, int b, std::size_t skip) {
  std::vector<char> seen(mesh.cell_count(), 0);
  std::vector<int> queue{a};
  seen[static_cast<std::size_t>(a)] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    for (int k : mesh.portals_of(queue[q])) {
      if (static_cast<std::size_t>(k) == skip) continue;
      const int o = mesh.portals[static_cast<std::size_t>(k)].other(queue[q]);
      if (!seen[static_cast<std::size_t>(o)]) {
        seen[static_cast<std::size_t>(o)] = 1;
        queue.push_back(o);
      }
    }
  }
  return seen[static_cast<std::size_t>(b)] != 0;
}

// Two triangles of cells (0-1-2 and 4-5-6) joined through cell 3 by the bridges 2-3 and 3-4;
// a pendant cell 7 on 5; cells 8 and 9 joined by two parallel portals; cell 10 alone.
TEST(BridgeTree, HandGraph) {
  const ConvexMesh mesh =
      graph(11, {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {6, 4}, {5, 7}, {8, 9}, {9, 8}});
  const BridgeTree tree = bridge_tree(mesh);
  const std::vector<char> expected_bridges{0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0};
  EXPECT_EQ(tree.bridge, expected_bridges);
  const auto& c = tree.component;
  EXPECT_EQ(c[0], c[1]);
  EXPECT_EQ(c[1], c[2]);
  EXPECT_EQ(c[4], c[5]);
  EXPECT_EQ(c[5], c[6]);
  EXPECT_EQ(c[8], c[9]);
  EXPECT_NE(c[2], c[3]);
  EXPECT_NE(c[3], c[4]);
  EXPECT_NE(c[5], c[7]);
  EXPECT_NE(c[0], c[4]);
  EXPECT_NE(c[10], c[8]);
  EXPECT_EQ(tree.component_count(), 6U);  // {0,1,2} {3} {4,5,6} {7} {8,9} {10}

  // From the first triangle to the pendant cell: the triangle, 3, the second triangle, 7.
  std::vector<std::uint32_t> mark;
  const std::vector<int> from{c[1]};
  const std::vector<int> to{c[7]};
  mark_paths(tree, from, to, mark, 5);
  for (int cell = 0; cell < 11; ++cell) {
    const bool on_path = cell <= 7;
    EXPECT_EQ(mark[static_cast<std::size_t>(c[static_cast<std::size_t>(cell)])] == 5, on_path) << cell;
  }
  // Within one component only that component.
  mark_paths(tree, std::vector<int>{c[4]}, std::vector<int>{c[6]}, mark, 6);
  for (int cell = 0; cell < 11; ++cell) {
    EXPECT_EQ(mark[static_cast<std::size_t>(c[static_cast<std::size_t>(cell)])] == 6, cell >= 4 && cell <= 6) << cell;
  }
}

// Random sparse graphs: a portal is a bridge exactly when removing it disconnects its ends;
// cells share a component exactly when they are joined without crossing a bridge; and the
// forest's parent links are bridges.
TEST(BridgeTree, MatchesBruteForceOnRandomGraphs) {
  std::mt19937 rng(17);
  for (int round = 0; round < 300; ++round) {
    const int n = 1 + static_cast<int>(rng() % 14);
    const int m = static_cast<int>(rng() % static_cast<unsigned>(2 * n + 1));
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i < m; ++i) {
      const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
      const int b = static_cast<int>(rng() % static_cast<unsigned>(n));
      if (a != b) edges.emplace_back(a, b);
    }
    const ConvexMesh mesh = graph(static_cast<std::size_t>(n), edges);
    const BridgeTree tree = bridge_tree(mesh);
    ConvexMesh no_bridges;
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const bool is_bridge = !connected_without(mesh, edges[k].first, edges[k].second, k);
      EXPECT_EQ(tree.bridge[k] != 0, is_bridge) << "round " << round << " portal " << k;
      if (!is_bridge) no_bridges.portals.push_back(mesh.portals[k]);
    }
    no_bridges.index_portals(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const bool joined = connected_without(no_bridges, a, b, no_bridges.portals.size());
        EXPECT_EQ(tree.component[static_cast<std::size_t>(a)] == tree.component[static_cast<std::size_t>(b)], joined)
            << "round " << round << " cells " << a << ", " << b;
      }
    }
    for (std::size_t comp = 0; comp < tree.component_count(); ++comp) {
      const int p = tree.parent[comp];
      if (p < 0) {
        EXPECT_EQ(tree.depth[comp], 0);
        continue;
      }
      EXPECT_EQ(tree.depth[comp], tree.depth[static_cast<std::size_t>(p)] + 1);
      bool linked = false;
      for (std::size_t k = 0; k < edges.size(); ++k) {
        const int ca = tree.component[static_cast<std::size_t>(edges[k].first)];
        const int cb = tree.component[static_cast<std::size_t>(edges[k].second)];
        linked = linked || (tree.bridge[k] &&
                            ((ca == p && cb == static_cast<int>(comp)) || (cb == p && ca == static_cast<int>(comp))));
      }
      EXPECT_TRUE(linked) << "round " << round << " component " << comp;
    }
  }
}

}  // namespace
}  // namespace cellfly::geometry
