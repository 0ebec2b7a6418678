// global == the reference visibility method, and an independent brute-force visibility graph,
// on random instances.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "core/global/brute_force_shortest_path.hpp"
#include "core/global/path_checks.hpp"
#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::core::global {
namespace {

using cellfly::testing::brute_force_shortest_path;
using cellfly::testing::BruteForcePath;
using cellfly::testing::uniform_in;

PlanStatus expected_status(const BruteForcePath& bf) {
  if (!bf.covered_start) return PlanStatus::StartUncovered;
  if (!bf.covered_goal) return PlanStatus::GoalUncovered;
  return bf.found ? PlanStatus::Planned : PlanStatus::Disconnected;
}

// `same_sequence`: also require the same association (not when start or goal lies on a cell
// boundary, where either cell serves it).
void check_equal_with(const std::vector<Disk>& disks, const Vec2& s, const Vec2& t, bool same_sequence,
                      const GlobalOptions& options);

// Both searches (the interval search over the navigation mesh and A* over the corner graph) are
// checked, each against the reference and the brute force.
void check_equal(const std::vector<Disk>& disks, const Vec2& s, const Vec2& t, bool same_sequence = true) {
  for (const auto search : {GlobalOptions::Search::Intervals, GlobalOptions::Search::Corners}) {
    GlobalOptions options;
    options.search = search;
    options.landmarks_from_corners = 0;  // landmark bounds on these small graphs too
    if (search == GlobalOptions::Search::Corners) {
      RC_LOG() << "corner graph" << std::endl;
    } else {
      RC_LOG() << "intervals" << std::endl;
    }
    check_equal_with(disks, s, t, same_sequence, options);
  }
}

void check_equal_with(const std::vector<Disk>& disks, const Vec2& s, const Vec2& t, bool same_sequence,
                      const GlobalOptions& options) {
  const GlobalNetwork net(disks, {}, options);
  RC_ASSERT(net.uses_corner_graph() == (options.search == GlobalOptions::Search::Corners));
  QueryStats stats;
  const PlanResult r = net.query(s, t, &stats);
  RC_CLASSIFY(!r.feasible(), "infeasible");
  RC_CLASSIFY(r.feasible() && stats.straight, "straight");
  RC_CLASSIFY(r.feasible() && !stats.straight, "searched");
  Scenario sc;
  for (std::size_t i = 0; i < disks.size(); ++i)
    sc.stations.push_back({"g" + std::to_string(i), disks[i].center, disks[i].radius});
  sc.start = s;
  sc.goal = t;
  const PlanResult vis = visibility::VisibilityPlanner().plan(sc);
  RC_ASSERT(r.status == vis.status);
  if (vis.feasible()) {
    RC_LOG() << "global " << r.length << " visibility " << vis.length << "\n";
    RC_ASSERT(std::abs(r.length - vis.length) <= 1e-9 * std::max(1.0, vis.length));
    RC_LOG() << "sequences: " << ::testing::PrintToString(r.sequence) << " vs "
             << ::testing::PrintToString(vis.sequence) << "\n";
    if (same_sequence) RC_ASSERT(r.sequence == vis.sequence);
  }
  const BruteForcePath bf = brute_force_shortest_path(disks, s, t);
  RC_ASSERT(r.status == expected_status(bf));
  if (!bf.found) return;
  RC_LOG() << "global " << r.length << " brute force " << bf.length << "\n";
  RC_ASSERT(std::abs(r.length - bf.length) <= 1e-9 * std::max(1.0, bf.length));
  cellfly::testing::expect_valid_global_path(disks, s, t, r);
  RC_ASSERT(!::testing::Test::HasFailure());
}

void check_generated(Layout layout, int max_stations) {
  LayoutOptions o;
  o.layout = layout;
  o.stations = static_cast<std::size_t>(*uniform_in(1, max_stations + 1));
  if (layout == Layout::Hex) {
    o.isd = *uniform_in(600, 1001);
    o.hole_probability = 0.1;
  } else {
    const double side = 500.0 * std::sqrt(static_cast<double>(o.stations));
    o.width = o.height = *uniform_in(static_cast<int>(side), static_cast<int>(2.0 * side) + 1);
  }
  const auto seed = *uniform_in<std::uint64_t>(0, 1000000000);
  const Scenario sc = generate_instance(o, seed);
  RC_LOG() << sc.name << "\n";
  check_equal(sc.disks(), sc.start, sc.goal);
}

TEST(GlobalProperty, UniformLayoutsMatchVisibility) {
  cellfly::testing::check_seeded([] { check_generated(Layout::Uniform, 60); }, 4101, 400);
}

TEST(GlobalProperty, HexLayoutsMatchVisibility) {
  cellfly::testing::check_seeded([] { check_generated(Layout::Hex, 60); }, 4102, 400);
}

// Small unit-scale maps with unequal radii (nested, tangent-ish and far-apart disks), and
// start/goal anywhere in the box (often uncovered or disconnected).
TEST(GlobalProperty, UnequalRadiiMatchVisibility) {
  cellfly::testing::check_seeded(
      [] {
        const int n = *uniform_in(1, 25);
        std::vector<Disk> disks;
        for (int i = 0; i < n; ++i) {
          disks.push_back(
              {{*uniform_in(0, 5000) / 1000.0, *uniform_in(0, 5000) / 1000.0}, *uniform_in(150, 1500) / 1000.0});
        }
        const Vec2 s(*uniform_in(0, 5000) / 1000.0, *uniform_in(0, 5000) / 1000.0);
        const Vec2 t(*uniform_in(0, 5000) / 1000.0, *uniform_in(0, 5000) / 1000.0);
        check_equal(disks, s, t);
      },
      4103, 1500);
}

// Start and goal at lens corners and on portals: the degenerate places of the search.
TEST(GlobalProperty, EndpointsAtCornersMatchVisibility) {
  cellfly::testing::check_seeded(
      [] {
        LayoutOptions o;
        o.layout = Layout::Hex;
        o.stations = static_cast<std::size_t>(*uniform_in(2, 61));
        o.isd = *uniform_in(700, 1001);
        const Scenario sc = generate_instance(o, *uniform_in<std::uint64_t>(0, 1000000));
        const GlobalNetwork net(sc);
        const auto& portals = net.decomposition().portals;
        if (portals.empty()) return;
        auto pick = [&] {
          const auto& p = portals[static_cast<std::size_t>(*uniform_in<std::size_t>(0, portals.size()))];
          switch (*uniform_in(0, 3)) {
            case 0: return p.end0;
            case 1: return p.end1;
            default: return Vec2(0.5 * (p.end0 + p.end1));
          }
        };
        check_equal(sc.disks(), pick(), pick(), false);
      },
      4104, 300);
}

// Start and goal on the search mesh's own portals and inside its caps (cells with a single
// portal, which the search enters only when they hold the start or the goal).
TEST(GlobalProperty, EndpointsInCapsAndOnMeshPortalsMatchVisibility) {
  cellfly::testing::check_seeded(
      [] {
        LayoutOptions o;
        o.layout = *uniform_in(0, 2) == 0 ? Layout::Hex : Layout::Uniform;
        o.stations = static_cast<std::size_t>(*uniform_in(2, 61));
        o.isd = *uniform_in(600, 1001);
        const Scenario sc = generate_instance(o, *uniform_in<std::uint64_t>(0, 1000000));
        GlobalOptions intervals;
        intervals.search = GlobalOptions::Search::Intervals;
        const GlobalNetwork net(sc, intervals);
        RC_ASSERT(net.mesh() != nullptr);
        const geometry::NavigationMesh& mesh = *net.mesh();
        if (mesh.portals.empty()) return;
        auto pick = [&]() -> Vec2 {
          if (*uniform_in(0, 2) == 0) {
            const auto& p = mesh.portals[static_cast<std::size_t>(*uniform_in<std::size_t>(0, mesh.portals.size()))];
            const double s = *uniform_in(0, 4) / 3.0;  // an end, a third, two thirds, the other end
            return Vec2(p.end0 + s * (p.end1 - p.end0));
          }
          const auto& c = mesh.cells[static_cast<std::size_t>(*uniform_in<std::size_t>(0, mesh.cells.size()))];
          if (c.kind != geometry::NavigationMesh::Kind::Cap) return c.pts[2];
          // Halfway from the chord's midpoint to the arc, away from the centre.
          const Vec2 m = 0.5 * (c.pts[0] + c.pts[1]);
          const Vec2 out = m - c.pts[2];
          const double d = out.norm();
          return d > 0.0 ? Vec2(m + (0.5 * (c.radius - d) / d) * out) : m;
        };
        check_equal(sc.disks(), pick(), pick(), false);
      },
      4105, 400);
}

}  // namespace
}  // namespace cellfly::core::global
