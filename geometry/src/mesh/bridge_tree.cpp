#include "cellfly/geometry/bridge_tree.hpp"

#include <algorithm>

#include "cellfly/geometry/disjoint_sets.hpp"

namespace cellfly::geometry {

namespace {

// The portals that are bridges of the cell graph: Tarjan's low-link, iteratively (the graph
// has hundreds of thousands of cells). Parallel portals between two cells are not bridges:
// only the portal a cell was entered by is skipped when looking back.
std::vector<char> find_bridges(const ConvexMesh& mesh) {
  const std::size_t n = mesh.cell_count();
  std::vector<char> bridge(mesh.portals.size(), 0);
  std::vector<int> order(n, -1);
  std::vector<int> low(n, 0);
  struct Frame {
    int cell;
    int via;   // the portal the cell was entered by (-1 at a root)
    int next;  // position in the cell's row
  };
  std::vector<Frame> stack;
  int counter = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (order[root] >= 0) continue;
    order[root] = low[root] = counter++;
    stack.push_back({static_cast<int>(root), -1, 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      const auto row = mesh.portals_of(f.cell);
      if (f.next < static_cast<int>(row.size())) {
        const int k = row[static_cast<std::size_t>(f.next++)];
        if (k == f.via) continue;
        const int other = mesh.portals[static_cast<std::size_t>(k)].other(f.cell);
        const auto o = static_cast<std::size_t>(other);
        if (order[o] < 0) {
          order[o] = low[o] = counter++;
          stack.push_back({other, k, 0});
        } else {
          low[static_cast<std::size_t>(f.cell)] = std::min(low[static_cast<std::size_t>(f.cell)], order[o]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (stack.empty()) break;
      const auto c = static_cast<std::size_t>(done.cell);
      const auto p = static_cast<std::size_t>(stack.back().cell);
      low[p] = std::min(low[p], low[c]);
      if (low[c] > order[p]) bridge[static_cast<std::size_t>(done.via)] = 1;
    }
  }
  return bridge;
}

}  // namespace

BridgeTree bridge_tree(const ConvexMesh& mesh) {
  const std::size_t n = mesh.cell_count();
  BridgeTree tree;
  tree.bridge = find_bridges(mesh);
  const std::vector<char>& bridge = tree.bridge;
  DisjointSets parts(n);
  for (std::size_t k = 0; k < mesh.portals.size(); ++k) {
    if (!bridge[k]) parts.join_into(mesh.portals[k].cell_a, mesh.portals[k].cell_b);
  }
  int count = 0;
  tree.component = parts.labels(count);
  // The forest: components joined by bridges, rooted breadth first.
  const auto m = static_cast<std::size_t>(count);
  std::vector<int> offsets(m + 1, 0);
  for (std::size_t k = 0; k < mesh.portals.size(); ++k) {
    if (!bridge[k]) continue;
    ++offsets[static_cast<std::size_t>(tree.component[static_cast<std::size_t>(mesh.portals[k].cell_a)]) + 1];
    ++offsets[static_cast<std::size_t>(tree.component[static_cast<std::size_t>(mesh.portals[k].cell_b)]) + 1];
  }
  for (std::size_t i = 0; i < m; ++i) offsets[i + 1] += offsets[i];
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  std::vector<int> links(static_cast<std::size_t>(offsets[m]));
  for (std::size_t k = 0; k < mesh.portals.size(); ++k) {
    if (!bridge[k]) continue;
    const int a = tree.component[static_cast<std::size_t>(mesh.portals[k].cell_a)];
    const int b = tree.component[static_cast<std::size_t>(mesh.portals[k].cell_b)];
    links[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
    links[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
  }
  tree.parent.assign(m, -1);
  tree.depth.assign(m, -1);
  std::vector<int> queue;
  queue.reserve(m);
  for (std::size_t root = 0; root < m; ++root) {
    if (tree.depth[root] >= 0) continue;
    tree.depth[root] = 0;
    queue.assign(1, static_cast<int>(root));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto u = static_cast<std::size_t>(queue[q]);
      for (int j = offsets[u]; j < offsets[u + 1]; ++j) {
        const auto v = static_cast<std::size_t>(links[static_cast<std::size_t>(j)]);
        if (tree.depth[v] >= 0) continue;
        tree.depth[v] = tree.depth[u] + 1;
        tree.parent[v] = static_cast<int>(u);
        queue.push_back(static_cast<int>(v));
      }
    }
  }
  return tree;
}

void mark_bridges(const BridgeTree& tree, ConvexMesh& mesh) {
  for (std::size_t k = 0; k < mesh.portals.size(); ++k) mesh.portals[k].bridge = tree.bridge[k] != 0;
}

void mark_paths(const BridgeTree& tree, std::span<const int> from, std::span<const int> to,
                std::vector<std::uint32_t>& mark, std::uint32_t stamp) {
  if (mark.size() < tree.component_count()) mark.resize(tree.component_count(), 0);
  for (int a0 : from) {
    for (int b0 : to) {
      int a = a0;
      int b = b0;
      auto up = [&](int& x) {
        mark[static_cast<std::size_t>(x)] = stamp;
        x = tree.parent[static_cast<std::size_t>(x)];
      };
      while (a >= 0 && b >= 0 && tree.depth[static_cast<std::size_t>(a)] > tree.depth[static_cast<std::size_t>(b)])
        up(a);
      while (a >= 0 && b >= 0 && tree.depth[static_cast<std::size_t>(b)] > tree.depth[static_cast<std::size_t>(a)])
        up(b);
      while (a >= 0 && b >= 0 && a != b) {
        up(a);
        up(b);
      }
      if (a >= 0 && a == b) mark[static_cast<std::size_t>(a)] = stamp;
    }
  }
}

}  // namespace cellfly::geometry
