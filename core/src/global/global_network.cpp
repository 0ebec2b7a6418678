#include "cellfly/core/global/global_network.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "cellfly/core/path_result.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/geometry/disjoint_sets.hpp"
#include "cellfly/geometry/segment_disk.hpp"
#include "corner_graph_search.hpp"
#include "mesh_search.hpp"
#include "power_walk.hpp"
#include "search_strategy.hpp"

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
  if (options.search != GlobalOptions::Search::Intervals)
    search_ = detail::CornerGraphSearch::build(dec_, tol_, options);
  if (!search_) search_ = std::make_unique<detail::MeshSearch>(dec_, tol_);
}

GlobalNetwork::GlobalNetwork(const Scenario& scenario, const GlobalOptions& options)
    : GlobalNetwork(scenario.disks(), scenario.uav, options) {}

GlobalNetwork::~GlobalNetwork() = default;
GlobalNetwork::GlobalNetwork(GlobalNetwork&&) noexcept = default;
GlobalNetwork& GlobalNetwork::operator=(GlobalNetwork&&) noexcept = default;

bool GlobalNetwork::uses_corner_graph() const {
  return dynamic_cast<const detail::CornerGraphSearch*>(search_.get()) != nullptr;
}

const geometry::NavigationMesh* GlobalNetwork::mesh() const {
  const auto* by_mesh = dynamic_cast<const detail::MeshSearch*>(search_.get());
  return by_mesh != nullptr ? &by_mesh->navigation_mesh() : nullptr;
}

QueryWorkspace::QueryWorkspace(const GlobalNetwork& network)
    : strategy_(network.search_.get()), search_(strategy_ != nullptr ? strategy_->make_workspace() : nullptr) {}
QueryWorkspace::~QueryWorkspace() = default;
QueryWorkspace::QueryWorkspace(QueryWorkspace&&) noexcept = default;
QueryWorkspace& QueryWorkspace::operator=(QueryWorkspace&&) noexcept = default;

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
  QueryWorkspace workspace(*this);
  return query(start, goal, workspace, stats);
}

PlanResult GlobalNetwork::query(const Vec2& start, const Vec2& goal, QueryWorkspace& workspace,
                                QueryStats* stats) const {
  if (workspace.strategy_ != search_.get()) {
    throw std::invalid_argument("GlobalNetwork::query: the workspace was made for another network");
  }
  const auto t0 = std::chrono::steady_clock::now();
  QueryStats local;
  QueryStats& st = stats ? *stats : local;
  st = {};
  PlanResult result;
  if (degenerate()) {
    result = fallback_query(start, goal);
  } else {
    try {
      result = exact_query(start, goal, *workspace.search_, st);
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

PlanResult GlobalNetwork::exact_query(const Vec2& start, const Vec2& goal, detail::SearchWorkspace& workspace,
                                      QueryStats& st) const {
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

  const detail::QueryEnds ends{start, goal, start_cells, goal_cells};
  associate(search_->shortest_path(ends, workspace, st).bends, start_cells, result);
  return result;
}

std::size_t GlobalNetwork::memory_bytes() const {
  return dec_.memory_bytes() + (search_ ? search_->memory_bytes() : 0) + power_grid_.memory_bytes() +
         component_.capacity() * sizeof(int);
}

}  // namespace cellfly::core::global
