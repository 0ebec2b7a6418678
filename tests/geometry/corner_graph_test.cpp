#include "cellfly/geometry/corner_graph.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "cellfly/geometry/disk_index.hpp"
#include "cellfly/geometry/tolerance.hpp"
#include "cellfly/geometry/union_corners.hpp"
#include "core/global/brute_force_shortest_path.hpp"
#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::geometry {
namespace {

using cellfly::testing::uniform_in;

double tolerance(const std::vector<Disk>& disks) {
  double rmax = 0.0;
  for (const Disk& d : disks) rmax = std::max(rmax, d.radius);
  return 2.0 * slack(rmax);
}

CornerGraph build(const std::vector<Disk>& disks, bool full_sweeps = false) {
  CornerGraphOptions options;
  options.max_steps_per_corner = std::numeric_limits<double>::infinity();
  options.full_sweeps = full_sweeps;
  std::optional<CornerGraph> g = build_corner_graph(decompose_coverage(disks), tolerance(disks), options);
  if (!g) throw std::logic_error("no corner graph without a budget");
  return *g;
}

// A point on a 1e-6 m grid, to match corners found two ways.
using Key = std::pair<long long, long long>;
Key key(const Vec2& p) { return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6)}; }
using Segment = std::pair<Key, Key>;
Segment segment(const Vec2& a, const Vec2& b) {
  const Key ka = key(a);
  const Key kb = key(b);
  return ka < kb ? Segment{ka, kb} : Segment{kb, ka};
}

// The graph's segments between distinct points, each once.
std::vector<Segment> segments(const CornerGraph& g) {
  std::vector<Segment> out;
  for (std::size_t v = 0; v < g.corner_count(); ++v) {
    for (const CornerEdge& e : g.edges_of(static_cast<int>(v))) {
      if (key(g.corners[v]) != key(g.corners[static_cast<std::size_t>(e.to)])) {
        out.push_back(segment(g.corners[v], g.corners[static_cast<std::size_t>(e.to)]));
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Independently: every pair of the union's corners whose segment stays in the union and whose
// line leaves each end's wedge on one side (the visibility method's own corner rule, both ways).
std::vector<Segment> brute_force_segments(const std::vector<Disk>& disks) {
  const DiskIndex index(disks);
  const std::vector<UnionCorner> corners = union_corners(index);
  std::vector<Segment> out;
  for (std::size_t a = 0; a < corners.size(); ++a) {
    for (std::size_t b = a + 1; b < corners.size(); ++b) {
      const Vec2& p = corners[a].point;
      const Vec2& q = corners[b].point;
      if (key(p) == key(q) || !cellfly::testing::segment_in_union(p, q, disks)) continue;
      const bool taut = may_bend_arriving(corners[a], p - q, index) && may_bend_arriving(corners[a], q - p, index) &&
                        may_bend_arriving(corners[b], q - p, index) && may_bend_arriving(corners[b], p - q, index);
      if (taut) out.push_back(segment(p, q));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Two disks 900 m apart: the lens tips see each other along the chord, but the chord cuts
// both tips' wedges (symmetric about it), so no shortest path bends at both: no edge.
TEST(CornerGraph, LensTipsOfTwoDisksAreNotJoined) {
  const CornerGraph g = build({{{0.0, 0.0}, 500.0}, {{900.0, 0.0}, 500.0}});
  ASSERT_EQ(g.corner_count(), 2u);
  EXPECT_TRUE(g.edges.empty());
}

// Three disks in a row, 900 m apart: tips (450, +-h) and (1350, +-h), h = sqrt(500^2 - 450^2).
// Inside the middle disk every tip of one lens sees both tips of the other; the wedges point
// away from the row, so the two level segments (900 m) and the two diagonals (through the
// middle centre: a diameter, 1000 m) are taut; each lens's own chord is not.
TEST(CornerGraph, TipsOfNeighbouringLensesAreJoinedAcrossTheMiddleDisk) {
  const CornerGraph g = build({{{0.0, 0.0}, 500.0}, {{900.0, 0.0}, 500.0}, {{1800.0, 0.0}, 500.0}});
  ASSERT_EQ(g.corner_count(), 4u);
  const double h = std::sqrt(500.0 * 500.0 - 450.0 * 450.0);
  std::vector<std::pair<Segment, double>> found;
  for (std::size_t v = 0; v < g.corner_count(); ++v) {
    for (const CornerEdge& e : g.edges_of(static_cast<int>(v))) {
      EXPECT_NEAR(e.length, (g.corners[v] - g.corners[static_cast<std::size_t>(e.to)]).norm(), 1e-9);
      found.emplace_back(segment(g.corners[v], g.corners[static_cast<std::size_t>(e.to)]), e.length);
    }
  }
  ASSERT_EQ(found.size(), 8u);  // four segments, both ways
  std::sort(found.begin(), found.end());
  const std::vector<std::pair<Segment, double>> expected_once = {
      {segment({450.0, h}, {1350.0, h}), 900.0},
      {segment({450.0, -h}, {1350.0, -h}), 900.0},
      {segment({450.0, h}, {1350.0, -h}), 1000.0},
      {segment({450.0, -h}, {1350.0, h}), 1000.0},
  };
  for (const auto& [s, len] : expected_once) {
    const auto n = std::count_if(found.begin(), found.end(), [&](const auto& f) { return f.first == s; });
    EXPECT_EQ(n, 2);
    const auto it = std::find_if(found.begin(), found.end(), [&](const auto& f) { return f.first == s; });
    ASSERT_NE(it, found.end());
    EXPECT_NEAR(it->second, len, 1e-9);
  }
}

// Where every corner sees many others the build gives up within its budget.
TEST(CornerGraph, GivesUpOnOpenCoverageWithinItsBudget) {
  std::vector<Disk> disks;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) disks.push_back({{300.0 * i + 37.0 * (j % 3), 300.0 * j + 53.0 * (i % 4)}, 500.0});
  }
  const CoverageDecomposition dec = decompose_coverage(disks);
  CornerGraphOptions tight;
  tight.max_steps_per_corner = 1.0;
  EXPECT_FALSE(build_corner_graph(dec, tolerance(disks), tight).has_value());
  CornerGraphOptions unlimited;
  unlimited.max_steps_per_corner = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(build_corner_graph(dec, tolerance(disks), unlimited).has_value());
}

std::vector<Disk> random_disks() {
  const int n = *uniform_in(2, 26);
  const bool equal = *uniform_in(0, 2) == 0;
  const int side = *uniform_in(1500, 5001);
  std::vector<Disk> disks;
  for (int i = 0; i < n; ++i) {
    disks.push_back({{static_cast<double>(*uniform_in(0, side)), static_cast<double>(*uniform_in(0, side))},
                     equal ? 500.0 : static_cast<double>(*uniform_in(200, 800))});
  }
  return disks;
}

TEST(CornerGraphProperty, EdgesAreTheTautSegmentsInTheUnion) {
  cellfly::testing::check_seeded(
      [] {
        const std::vector<Disk> disks = random_disks();
        const std::vector<Segment> got = segments(build(disks));
        const std::vector<Segment> want = brute_force_segments(disks);
        RC_LOG() << got.size() << " segments, brute force " << want.size() << "\n";
        RC_ASSERT(got == want);
      },
      4301, 300);
}

TEST(CornerGraphProperty, HalfPlaneSweepsFindWhatFullSweepsFind) {
  cellfly::testing::check_seeded(
      [] {
        const std::vector<Disk> disks = random_disks();
        const CornerGraph half = build(disks);
        const CornerGraph full = build(disks, true);
        RC_ASSERT(half.corner_count() == full.corner_count());
        RC_ASSERT(half.offsets == full.offsets);
        for (std::size_t v = 0; v < half.corner_count(); ++v) {
          std::vector<int> a;
          std::vector<int> b;
          for (const CornerEdge& e : half.edges_of(static_cast<int>(v))) a.push_back(e.to);
          for (const CornerEdge& e : full.edges_of(static_cast<int>(v))) b.push_back(e.to);
          std::sort(a.begin(), a.end());
          std::sort(b.begin(), b.end());
          RC_ASSERT(a == b);
        }
      },
      4302, 300);
}

// Angle of direction d from the x axis, in [0, 2 pi).
double angle_of(const Vec2& d) {
  const double a = std::atan2(d.y(), d.x());
  return a < 0.0 ? a + 2.0 * std::numbers::pi : a;
}

// Whether the turn back -> v -> onward (directions from v) wraps v's wedge: both wedge rays in
// the cone of less than pi between the two legs, loosened (slack > 0) or tightened (slack < 0)
// by `slack` radians; a straight pass (legs pi apart, within the slack) always does.
bool wraps_wedge(const CornerWedge& w, const Vec2& back, const Vec2& onward, double slack) {
  const double turn = std::atan2(cross(back, onward), back.dot(onward));  // from back to onward
  if (std::abs(turn) >= std::numbers::pi - slack) return true;
  for (const Vec2& ray : {w.ray_a, w.ray_b}) {
    const double at = std::atan2(cross(back, ray), back.dot(ray));
    const bool inside = turn > 0.0 ? at >= -slack && at <= turn + slack : at <= slack && at >= turn - slack;
    if (!inside) return false;
  }
  return true;
}

// Each corner's edges are sorted by angle, which gives their directions; a path arriving along
// any edge may go on by exactly the edges whose turn wraps the wedge (a brute force over the
// wedge's rays), up to the margin.
TEST(CornerGraphProperty, OnwardEdgesAreTheTurnsThatWrapTheWedge) {
  int turns = 0;
  int kept = 0;
  cellfly::testing::check_seeded(
      [&] {
        const std::vector<Disk> disks = random_disks();
        const CornerGraph g = build(disks);
        for (std::size_t v = 0; v < g.corner_count(); ++v) {
          const auto edges = g.edges_of(static_cast<int>(v));
          for (std::size_t i = 0; i < edges.size(); ++i) {
            RC_ASSERT(edges[i].angle >= 0.0F);
            RC_ASSERT(edges[i].angle < static_cast<float>(2.0 * std::numbers::pi));
            if (i > 0) RC_ASSERT(edges[i - 1].angle <= edges[i].angle);
            const Vec2 d = g.corners[static_cast<std::size_t>(edges[i].to)] - g.corners[v];
            const double off =
                std::remainder(g.direction_angle(static_cast<int>(v), edges[i]) - angle_of(d), 2.0 * std::numbers::pi);
            RC_ASSERT(std::abs(off) < 1e-5);
          }
        }
        for (std::size_t u = 0; u < g.corner_count(); ++u) {
          for (const CornerEdge& in : g.edges_of(static_cast<int>(u))) {
            const auto v = static_cast<std::size_t>(in.to);
            if (g.wedges[v].ray_a.squaredNorm() == 0.0) continue;
            const Vec2 back = g.corners[u] - g.corners[v];
            const auto onward = g.onward_edges(in.to, g.direction_angle(static_cast<int>(u), in));
            for (const CornerEdge& out : g.edges_of(in.to)) {
              const Vec2 d = g.corners[static_cast<std::size_t>(out.to)] - g.corners[v];
              const bool listed =
                  std::any_of(onward.begin(), onward.end(), [&](const CornerEdge& e) { return e.to == out.to; });
              RC_LOG() << "corner " << v << " from " << u << " to " << out.to << " listed " << listed << "\n";
              if (wraps_wedge(g.wedges[v], back, d, -1e-3)) RC_ASSERT(listed);
              if (listed) RC_ASSERT(wraps_wedge(g.wedges[v], back, d, 1e-3));
              ++turns;
              kept += listed ? 1 : 0;
            }
          }
        }
      },
      4303, 300);
  // Both kinds occur: the test would pass vacuously if onward_edges kept all or none.
  EXPECT_GT(kept, turns / 10);
  EXPECT_LT(kept, turns - turns / 10);
}

}  // namespace
}  // namespace cellfly::geometry
