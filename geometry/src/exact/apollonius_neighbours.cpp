#include "cellfly/geometry/apollonius_neighbours.hpp"

#include <CGAL/Apollonius_graph_2.h>
#include <CGAL/Apollonius_graph_filtered_traits_2.h>
#include <CGAL/Apollonius_graph_hierarchy_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_utils_2.h>

#include <bit>
#include <cstdint>
#include <unordered_map>

namespace cellfly::geometry {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Traits = CGAL::Apollonius_graph_filtered_traits_2<Kernel>;
using Graph = CGAL::Apollonius_graph_hierarchy_2<Traits>;
using Site = Traits::Site_2;
using Point = Traits::Point_2;

// A disk's exact doubles, as the graph stores them: its vertices are found again by these.
struct SiteKey {
  std::uint64_t x, y, r;
  bool operator==(const SiteKey&) const = default;
};
struct SiteKeyHash {
  std::size_t operator()(const SiteKey& k) const {
    return std::hash<std::uint64_t>()(k.x ^ (k.y * 0x9e3779b97f4a7c15ULL) ^ (k.r * 0xc2b2ae3d27d4eb4fULL));
  }
};
SiteKey key_of(double x, double y, double r) {
  return {std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y), std::bit_cast<std::uint64_t>(r)};
}

}  // namespace

std::vector<std::pair<int, int>> apollonius_neighbours(const std::vector<Disk>& disks) {
  std::vector<std::pair<int, int>> pairs;
  if (disks.size() < 2) return pairs;
  std::vector<Site> sites;
  sites.reserve(disks.size());
  for (const Disk& d : disks) sites.emplace_back(Point(d.center.x(), d.center.y()), d.radius);
  Graph graph;
  graph.insert(sites.begin(), sites.end());
  // The first disk with each key stands for the graph's vertex of that key, if there is one.
  std::unordered_map<SiteKey, int, SiteKeyHash> first;
  for (std::size_t i = 0; i < disks.size(); ++i)
    first.try_emplace(key_of(disks[i].center.x(), disks[i].center.y(), disks[i].radius), static_cast<int>(i));
  auto station_of = [&](Graph::Vertex_handle v) {
    const Site& s = v->site();
    return first.at(key_of(s.point().x(), s.point().y(), s.weight()));
  };
  std::vector<char> is_vertex(disks.size(), 0);
  for (auto v = graph.finite_vertices_begin(); v != graph.finite_vertices_end(); ++v)
    is_vertex[static_cast<std::size_t>(station_of(v))] = 1;
  for (auto e = graph.finite_edges_begin(); e != graph.finite_edges_end(); ++e) {
    const auto face = e->first;
    const int i = e->second;
    const int a = station_of(face->vertex(CGAL::Triangulation_cw_ccw_2::ccw(i)));
    const int b = station_of(face->vertex(CGAL::Triangulation_cw_ccw_2::cw(i)));
    if (a != b) pairs.emplace_back(a, b);
  }
  // A disk that is not a vertex lies inside another: the vertex nearest to its centre in the
  // additively weighted distance |x - c| - r holds it (that distance is <= -r there).
  for (std::size_t k = 0; k < disks.size(); ++k) {
    if (is_vertex[k]) continue;
    const Graph::Vertex_handle v = graph.nearest_neighbor(Point(disks[k].center.x(), disks[k].center.y()));
    pairs.emplace_back(static_cast<int>(k), station_of(v));
  }
  return pairs;
}

}  // namespace cellfly::geometry
