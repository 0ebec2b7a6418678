#include "cellfly/core/global/global_network.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "cellfly/core/path_result.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/segment_disk.hpp"
#include "corner_search.hpp"
#include "interval_search.hpp"
#include "power_walk.hpp"

namespace cellfly::core::global {

namespace {

std::vector<int> components(const geometry::CoverageDecomposition& dec) {
  geometry::DisjointSets parts(dec.station_count());
  for (const geometry::Portal& p : dec.portals) parts.join_into(p.cell_a, p.cell_b);
  std::vector<int> component(dec.station_count());
  for (std::size_t i = 0; i < component.size(); ++i) component[i] = parts.find(static_cast<int>(i));
  return component;
}

double length_tolerance(const std::vector<Disk>& disks) {
  double rmax = 0.0;
  for (const Disk& d : disks) rmax = std::max(rmax, d.radius);
  return 2.0 * geometry::slack(rmax);
}

std::vector<std::pair<Vec2, Vec2>> disk_boxes(const geometry::CoverageDecomposition& dec) {
  std::vector<std::pair<Vec2, Vec2>> boxes;
  boxes.reserve(dec.station_count());
  for (const Disk& d : dec.disks)
    boxes.emplace_back(d.center - Vec2(d.radius, d.radius), d.center + Vec2(d.radius, d.radius));
  return boxes;
}

std::vector<std::pair<Vec2, Vec2>> mesh_boxes(const geometry::NavigationMesh& nav) {
  std::vector<std::pair<Vec2, Vec2>> boxes;
  boxes.reserve(nav.cells.size());
  for (std::size_t c = 0; c < nav.cells.size(); ++c) boxes.push_back(nav.bounds(static_cast<int>(c)));
  return boxes;
}

}  // namespace

GlobalNetwork::GlobalNetwork(const std::vector<Disk>& disks, UavParams uav, const GlobalOptions& options)
    : uav_(uav), tol_(length_tolerance(disks)), disks_(disks) {
  try {
    build(options);
  } catch (const std::invalid_argument&) {
    throw;  // bad input, not an inconsistency
  } catch (const std::logic_error& e) {
    degenerate_reason_ = e.what();
    if (degenerate_reason_.empty()) degenerate_reason_ = "inconsistent decomposition";
    return;
  }
}

const std::vector<Disk>& GlobalNetwork::all_disks() const { return disks_.empty() ? dec_.disks : disks_; }

void GlobalNetwork::build(const GlobalOptions& options) {
  dec_ = geometry::decompose_coverage(disks_);
  // The decomposition holds them, in the same order: no second copy while the rest is built.
  std::vector<Disk>().swap(disks_);
  power_grid_ = BoxGrid(disk_boxes(dec_), tol_);
  component_ = components(dec_);
  if (options.search != GlobalOptions::Search::Intervals) {
    geometry::CornerGraphOptions graph;
    if (options.search == GlobalOptions::Search::Corners)
      graph.max_steps_per_corner = std::numeric_limits<double>::infinity();
    else
      graph.max_steps_per_corner = options.max_sweep_steps_per_corner;
    corners_ = geometry::build_corner_graph(dec_, tol_, graph);
  }
  if (corners_) {
    if (corners_->corner_count() >= options.landmarks_from_corners) {
      const std::size_t count =
          options.landmarks ? *options.landmarks : automatic_landmark_count(*corners_, options.landmark_budget);
      landmarks_ = choose_landmarks(dec_, *corners_, tol_, count);
    }
    bridges_ = geometry::bridge_tree(dec_);
    std::vector<std::array<int, 2>> components(corners_->corner_count());
    for (std::size_t c = 0; c < components.size(); ++c) {
      const geometry::Portal& own = dec_.portals[static_cast<std::size_t>(corners_->portal_of[c])];
      components[c] = corners_->more_cells[c] != 0
                          ? std::array<int, 2>{-1, -1}
                          : std::array<int, 2>{bridges_.component[static_cast<std::size_t>(own.cell_a)],
                                               bridges_.component[static_cast<std::size_t>(own.cell_b)]};
    }
    corner_records_ = corner_records(*corners_, components);
    prepare_thread();
    return;
  }
  nav_ = geometry::build_navigation_mesh(dec_);
  search_mesh_ = geometry::merge_convex_cells(nav_);
  bridges_ = geometry::bridge_tree(search_mesh_.mesh);
  mesh_grid_ = BoxGrid(mesh_boxes(nav_), tol_);
  every_end_numbered_ = std::all_of(search_mesh_.mesh.portals.begin(), search_mesh_.mesh.portals.end(),
                                    [](const geometry::Portal& p) { return p.vertex0 >= 0 && p.vertex1 >= 0; });
  geometry::mark_bridges(bridges_, search_mesh_.mesh);
  prepare_thread();
}

GlobalNetwork::GlobalNetwork(const Scenario& scenario, const GlobalOptions& options)
    : GlobalNetwork(scenario.disks(), scenario.uav, options) {}

std::vector<int> GlobalNetwork::cells_at(const Vec2& p) const {
  std::vector<int> cells;
  int best = -1;
  double best_power = 0.0;
  for (int c : power_grid_.candidates(p)) {
    if (!dec_.has_cell[static_cast<std::size_t>(c)] || !dec_.disks[static_cast<std::size_t>(c)].contains(p)) continue;
    const double pw = dec_.power(c, p);
    if (best < 0 || pw < best_power) {
      best = c;
      best_power = pw;
    }
  }
  if (best < 0) return cells;
  // The least-power cell, and every cell reached through a portal that p lies on.
  cells.push_back(best);
  geometry::add_cells_through(dec_, p, tol_, cells);
  return cells;
}

std::vector<int> GlobalNetwork::mesh_cells_at(const Vec2& p) const {
  std::vector<int> cells;
  for (int c : mesh_grid_.candidates(p)) {
    if (nav_.contains(c, p, tol_)) cells.push_back(c);
  }
  return cells;
}

std::vector<int> GlobalNetwork::search_cells_at(const Vec2& p) const {
  std::vector<int> cells;
  for (int c : mesh_cells_at(p)) {
    const int m = search_mesh_.cell_of[static_cast<std::size_t>(c)];
    if (std::find(cells.begin(), cells.end(), m) == cells.end()) cells.push_back(m);
  }
  return cells;
}

void GlobalNetwork::associate(const std::vector<Vec2>& bends, const std::vector<int>& start_cells,
                              PlanResult& result) const {
  std::vector<int> sequence;
  std::vector<Vec2> points{bends.front()};
  int cell = detail::entering_cell(dec_, start_cells, bends[0], bends[1], tol_);
  sequence.push_back(cell);
  detail::LegCells leg;
  for (std::size_t m = 0; m + 1 < bends.size(); ++m) {
    const Vec2& p = bends[m];
    const Vec2& q = bends[m + 1];
    if (m > 0) {
      // A bend is a corner on the portal of the cells before and after it.
      std::vector<int> candidates{cell};
      for (int pi : dec_.portals_of(cell)) {
        const geometry::Portal& portal = dec_.portals[static_cast<std::size_t>(pi)];
        if (geometry::point_segment_distance(p, portal.end0, portal.end1) <= tol_)
          candidates.push_back(portal.other(cell));
      }
      const int next = detail::entering_cell(dec_, candidates, p, q, tol_);
      if (next != cell) {
        sequence.push_back(next);
        points.push_back(p);
        cell = next;
      }
    }
    if (!detail::walk_leg(dec_, cell, p, q, tol_, leg)) {
      // Only rounding can make a leg of the optimum leave the coverage: finish in q's cell.
      const std::vector<int> at_q = cells_at(q);
      if (!at_q.empty() && std::find(at_q.begin(), at_q.end(), leg.cells.back()) == at_q.end()) {
        leg.cells.push_back(at_q.front());
        leg.crossings.push_back(q);
      }
    }
    for (std::size_t k = 0; k < leg.crossings.size(); ++k) {
      sequence.push_back(leg.cells[k + 1]);
      points.push_back(leg.crossings[k]);
    }
    cell = leg.cells.back();
  }
  points.push_back(bends.back());
  (void)nudge_into_serving_disks(points, sequence, dec_.disks, NudgeStep::Fast);
  Scenario speed_only;
  speed_only.uav = uav_;
  fill_path(result, speed_only, sequence, points);
}

PlanResult GlobalNetwork::query(const Vec2& start, const Vec2& goal, QueryStats* stats) const {
  const auto t0 = std::chrono::steady_clock::now();
  QueryStats local;
  QueryStats& st = stats ? *stats : local;
  st = {};
  PlanResult result;
  if (degenerate()) {
    result = fallback_query(start, goal);
  } else {
    try {
      result = exact_query(start, goal, st);
      if (result.feasible() && !legs_in_their_disks(result)) result = fallback_query(start, goal);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::logic_error&) {
      result = fallback_query(start, goal);
    }
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

PlanResult GlobalNetwork::fallback_query(const Vec2& start, const Vec2& goal) const {
  Scenario scenario;
  const std::vector<Disk>& disks = all_disks();
  scenario.stations.reserve(disks.size());
  for (std::size_t i = 0; i < disks.size(); ++i) {
    scenario.stations.push_back({"g" + std::to_string(i), disks[i].center, disks[i].radius});
  }
  scenario.start = start;
  scenario.goal = goal;
  scenario.uav = uav_;
  visibility::VisibilityPlanner planner;
  PlanResult result = planner.plan(scenario);
  result.method = "global";
  result.stats = {};
  result.stats.fallbacks = 1;
  return result;
}

bool GlobalNetwork::legs_in_their_disks(const PlanResult& result) const {
  if (result.waypoints.size() != result.sequence.size() + 1) return false;
  for (std::size_t k = 0; k < result.sequence.size(); ++k) {
    const auto station = static_cast<std::size_t>(result.sequence[k]);
    if (station >= dec_.disks.size()) return false;
    const Disk& d = dec_.disks[station];
    if (!d.contains(result.waypoints[k]) || !d.contains(result.waypoints[k + 1])) return false;
  }
  return true;
}

PlanResult GlobalNetwork::exact_query(const Vec2& start, const Vec2& goal, QueryStats& st) const {
  const std::vector<int> start_cells = cells_at(start);
  if (start_cells.empty()) return infeasible_result(PlanStatus::StartUncovered, "global");
  const std::vector<int> goal_cells = cells_at(goal);
  if (goal_cells.empty()) return infeasible_result(PlanStatus::GoalUncovered, "global");
  if (component(start_cells.front()) != component(goal_cells.front())) {
    return infeasible_result(PlanStatus::Disconnected, "global");
  }
  PlanResult result;
  result.method = "global";

  // The straight segment, when it stays in the coverage.
  detail::LegCells leg;
  const int first = detail::entering_cell(dec_, start_cells, start, goal, tol_);
  if (detail::walk_leg(dec_, first, start, goal, tol_, leg)) {
    st.straight = true;
    associate({start, goal}, start_cells, result);
    return result;
  }

  if (corners_) {
    associate(corner_path(start, goal, start_cells, goal_cells, st).bends, start_cells, result);
    return result;
  }

  detail::SearchInput in;
  in.mesh = &search_mesh_.mesh;
  in.vertex_count = nav_.vertices.size();
  in.every_end_numbered = every_end_numbered_;
  in.start = start;
  in.goal = goal;
  in.tol = tol_;
  in.start_cells = search_cells_at(start);
  in.goal_cells = search_cells_at(goal);
  if (in.start_cells.empty() || in.goal_cells.empty()) {
    throw std::logic_error("global: a covered point lies in no cell of the navigation mesh");
  }
  for (int c : in.start_cells) {
    if (std::find(in.goal_cells.begin(), in.goal_cells.end(), c) != in.goal_cells.end()) {
      associate({start, goal}, start_cells, result);  // one convex cell holds both
      return result;
    }
  }
  in.component = bridges_.component.data();
  std::tie(in.allowed, in.allowed_stamp) = mark_allowed(in.start_cells, in.goal_cells);
  const detail::SearchPath path = detail::interval_search(in, st);
  if (!path.found) {
    // Start and goal share a component, so a path exists: losing it is a defect, not a status.
    throw std::logic_error("global: the interval search missed a path between connected cells");
  }
  associate(path.bends, start_cells, result);
  return result;
}

namespace {

// Per-thread storage of the corner-graph queries, reused by successive queries.
struct CornerQueryScratch {
  geometry::VisibilityScratch visibility;
  std::vector<int> seen;
  std::vector<std::uint32_t> allowed;  // components a path may use, where equal to the stamp
  std::uint32_t stamp = 0;
};

CornerQueryScratch& corner_query_scratch() {
  thread_local CornerQueryScratch scratch;
  return scratch;
}

}  // namespace

void GlobalNetwork::prepare_thread() const {
  if (degenerate()) return;
  (void)mark_allowed({}, {});  // sizes the component marks
  if (!corners_) {
    detail::prepare_interval_search(search_mesh_.mesh, nav_.vertices.size(), every_end_numbered_);
    return;
  }
  corner_query_scratch().visibility.prepare(corners_->corner_count());
  detail::prepare_corner_search(corners_->corner_count());
}

std::pair<const std::uint32_t*, std::uint32_t> GlobalNetwork::mark_allowed(const std::vector<int>& from_cells,
                                                                           const std::vector<int>& to_cells) const {
  std::vector<std::uint32_t>& allowed = corner_query_scratch().allowed;
  std::uint32_t& stamp = corner_query_scratch().stamp;
  if (++stamp == 0) {
    std::fill(allowed.begin(), allowed.end(), 0U);
    stamp = 1;
  }
  std::vector<int> from;
  std::vector<int> to;
  for (int c : from_cells) from.push_back(bridges_.component[static_cast<std::size_t>(c)]);
  for (int c : to_cells) to.push_back(bridges_.component[static_cast<std::size_t>(c)]);
  geometry::mark_paths(bridges_, from, to, allowed, stamp);
  return {allowed.data(), stamp};
}

detail::SearchPath GlobalNetwork::corner_path(const Vec2& start, const Vec2& goal, const std::vector<int>& start_cells,
                                              const std::vector<int>& goal_cells, QueryStats& stats) const {
  geometry::VisibilityScratch& scratch = corner_query_scratch().visibility;
  std::vector<int>& seen = corner_query_scratch().seen;
  detail::CornerSearchInput in;
  in.graph = &*corners_;
  in.landmarks = &landmarks_;
  in.start = start;
  in.goal = goal;
  in.tol = tol_;
  // The corners each end sees, where a path from it may bend.
  auto taut_seen = [&](const Vec2& p, const std::vector<int>& cells, std::vector<std::pair<int, double>>& out,
                       std::vector<std::pair<int, double>>* all) {
    seen.clear();
    geometry::visible_corners(*corners_, p, cells, tol_, scratch, seen);
    for (int c : seen) {
      const Vec2 d = corners_->corners[static_cast<std::size_t>(c)] - p;
      if (all != nullptr) all->emplace_back(c, d.norm());
      if (corners_->taut(c, d)) out.emplace_back(c, d.norm());
    }
  };
  in.records = corner_records_.data();
  std::tie(in.allowed, in.allowed_stamp) = mark_allowed(start_cells, goal_cells);
  taut_seen(start, start_cells, in.start_corners, nullptr);
  taut_seen(goal, goal_cells, in.goal_corners, &in.goal_seen);
  detail::SearchPath path = detail::corner_search(in, stats);
  if (!path.found) {
    // Start and goal share a component, so a path exists: losing it is a defect, not a status.
    throw std::logic_error("global: the corner search missed a path between connected cells");
  }
  return path;
}

std::size_t GlobalNetwork::memory_bytes() const {
  return dec_.memory_bytes() + (corners_ ? corners_->memory_bytes() : 0) + landmarks_.memory_bytes() +
         corner_records_.capacity() * sizeof(CornerRecord) + nav_.memory_bytes() + search_mesh_.memory_bytes() +
         bridges_.memory_bytes() + power_grid_.memory_bytes() + mesh_grid_.memory_bytes() +
         component_.capacity() * sizeof(int);
}

}  // namespace cellfly::core::global
