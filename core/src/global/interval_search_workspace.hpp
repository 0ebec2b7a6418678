#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cellfly/geometry/convex_mesh.hpp"
#include "cellfly/geometry/vec2.hpp"

namespace cellfly::core::global::detail {

using geometry::Vec2;

/// A node of the interval search: a root (the start or a corner) and the interval [lo, hi] of
/// a portal's parameter that it sees; `next` is the cell on the far side of the portal.
struct IntervalNode {
  Vec2 root;
  double lo = 0.0;
  double hi = 1.0;
  double g = 0.0;    ///< path length origin -> root
  double f = 0.0;    ///< the key: g + a lower bound on root -> interval, plus the potential there
  int root_id = -1;  ///< -1 for the origin (see the search's corner_id)
  int portal = -1;
  int next = -1;
  int parent = -1;
  int link = -1;  ///< the previous node this search made on the same portal
};

/// An entry of a direction's open list (a binary heap, least f first, then greatest g).
struct OpenEntry {
  double f;
  double g;
  int node;
};

/// One direction's storage, reused by successive searches (no allocation or clearing per
/// query): its nodes, its open list, and the best g of each corner, valid when its stamp is
/// the current search's.
struct DirectionWorkspace {
  struct RootBest {
    double g;
    std::uint32_t stamp;  ///< g is valid when this is the current search's stamp
  };
  std::vector<RootBest> roots;  // one cache line serves both
  std::uint32_t stamp = 0;
  std::vector<IntervalNode> nodes;
  std::vector<OpenEntry> heap;

  /// Starts a search with `ids` corner ids (sizing the storage when needed).
  void begin(std::size_t ids);
};

/// The latest node each direction made on each portal (each node links to the one before it),
/// in one entry: one read serves a node's own list and the other direction's.
struct PortalHeads {
  int last[2];
  std::uint32_t stamp;
};

/// PortalHeads per portal, valid where the stamp is the current search's.
struct PortalIndex {
  std::vector<PortalHeads> heads;
  std::uint32_t stamp = 0;

  void begin(std::size_t portals);
  PortalHeads& at(int k) {
    PortalHeads& h = heads[static_cast<std::size_t>(k)];
    if (h.stamp != stamp) h = {{-1, -1}, stamp};
    return h;
  }
};

/// The interval search's storage: one DirectionWorkspace per direction, and the portals' heads.
struct IntervalSearchWorkspace {
  DirectionWorkspace directions[2];
  PortalIndex portals;

  /// Sets the storage up for searches over `mesh` (with the vertex_count and
  /// every_end_numbered of their SearchInput), which the first search would otherwise touch
  /// for the first time.
  void prepare(const geometry::ConvexMesh& mesh, std::size_t vertex_count, bool every_end_numbered);
};

}  // namespace cellfly::core::global::detail
