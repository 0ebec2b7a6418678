#include "cellfly/core/outage_dp/outage_dp_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "cellfly/core/outage/outage_planner.hpp"
#include "cellfly/core/outage_dp/segment_outage.hpp"
#include "cellfly/core/outage_pieces.hpp"
#include "cellfly/core/path_result.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/disk_index.hpp"

namespace cellfly::core::outage_dp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Move {
  long dx = 0;
  long dy = 0;
};

// Moves in opposite pairs: moves[k ^ 1] undoes moves[k].
std::vector<Move> grid_moves(int neighbours) {
  std::vector<Move> half = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  if (neighbours == 16) half.insert(half.end(), {{1, 2}, {2, 1}, {2, -1}, {1, -2}});
  std::vector<Move> all;
  for (const Move& m : half) {
    all.push_back(m);
    all.push_back({-m.dx, -m.dy});
  }
  return all;
}

// The grid points origin + h (i, j), i < nx, j < ny, numbered i + nx j.
struct Grid {
  Vec2 origin{0.0, 0.0};
  double h = 1.0;
  long nx = 0;
  long ny = 0;

  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(nx * ny); }
  [[nodiscard]] Vec2 point(long i, long j) const {
    return origin + h * Vec2(static_cast<double>(i), static_cast<double>(j));
  }
  [[nodiscard]] Vec2 point(std::size_t v) const {
    const auto n = static_cast<long>(v);
    return point(n % nx, n / nx);
  }
  // The grid points within `radius` of p.
  [[nodiscard]] std::vector<std::size_t> near(const Vec2& p, double radius) const {
    std::vector<std::size_t> out;
    const long i0 = std::max(0L, static_cast<long>(std::floor((p.x() - radius - origin.x()) / h)));
    const long i1 = std::min(nx - 1, static_cast<long>(std::ceil((p.x() + radius - origin.x()) / h)));
    const long j0 = std::max(0L, static_cast<long>(std::floor((p.y() - radius - origin.y()) / h)));
    const long j1 = std::min(ny - 1, static_cast<long>(std::ceil((p.y() + radius - origin.y()) / h)));
    for (long j = j0; j <= j1; ++j) {
      for (long i = i0; i <= i1; ++i) {
        if ((point(i, j) - p).norm() <= radius) out.push_back(static_cast<std::size_t>(i + nx * j));
      }
    }
    return out;
  }
};

// The square over the disks, the start and the goal, one step beyond.
Grid make_grid(const Scenario& sc, double h, std::size_t levels, std::size_t max_states) {
  Vec2 lo = sc.start.cwiseMin(sc.goal);
  Vec2 hi = sc.start.cwiseMax(sc.goal);
  for (const Station& s : sc.stations) {
    lo = lo.cwiseMin(s.position - Vec2(s.radius, s.radius));
    hi = hi.cwiseMax(s.position + Vec2(s.radius, s.radius));
  }
  const double cells_x = std::floor((hi.x() - lo.x()) / h) + 2.0;
  const double cells_y = std::floor((hi.y() - lo.y()) / h) + 2.0;
  const double states = (cells_x * cells_y + 2.0) * static_cast<double>(levels);
  if (!(states <= static_cast<double>(max_states))) {
    std::ostringstream step;
    step << h;
    throw LimitError("outage-dp: a grid of step " + step.str() + " m has " +
                     std::to_string(static_cast<long long>(cells_x * cells_y)) + " points with " +
                     std::to_string(levels) + " outage levels each, more than " + std::to_string(max_states) +
                     " states; use a larger --grid");
  }
  return {lo, h, static_cast<long>(cells_x), static_cast<long>(cells_y)};
}

// Whether one disk contains both ends with a margin far above rounding: then the segment is
// covered (a disk is convex) and the exact test is not needed.
bool inside_one_disk(const geometry::DiskIndex& index, const Vec2& p, const Vec2& q) {
  for (int d : index.cell_disks(p)) {
    const Disk& disk = index.disk(static_cast<std::size_t>(d));
    const double r2 = disk.radius * disk.radius * (1.0 - 1e-9);
    if ((p - disk.center).squaredNorm() <= r2 && (q - disk.center).squaredNorm() <= r2) return true;
  }
  return false;
}

SegmentOutage profile(const geometry::DiskIndex& index, const Vec2& p, const Vec2& q) {
  if (inside_one_disk(index, p, q)) return {};
  std::vector<Disk> near;
  for (int d : index.disks_meeting_segment(p, q)) near.push_back(index.disk(static_cast<std::size_t>(d)));
  return segment_outage(p, q, near);
}

// The outage profiles of the grid's moves, computed when first asked for.
class MoveProfiles {
 public:
  MoveProfiles(const geometry::DiskIndex& index, const Grid& grid, std::vector<Move> moves)
      : index_(index),
        grid_(grid),
        moves_(std::move(moves)),
        known_(grid.size() * moves_.size() / 2, 0),
        profiles_(known_.size()) {}

  [[nodiscard]] const std::vector<Move>& moves() const { return moves_; }

  // The move k from grid point (i, j); the target must be on the grid.
  SegmentOutage get(long i, long j, std::size_t k) {
    if (k % 2 == 1) {
      const Move& m = moves_[k];
      return get(i + m.dx, j + m.dy, k ^ 1U).reversed();
    }
    const std::size_t slot = static_cast<std::size_t>(i + grid_.nx * j) * (moves_.size() / 2) + k / 2;
    if (!known_[slot]) {
      const Move& m = moves_[k];
      profiles_[slot] = profile(index_, grid_.point(i, j), grid_.point(i + m.dx, j + m.dy));
      known_[slot] = 1;
    }
    return profiles_[slot];
  }

 private:
  const geometry::DiskIndex& index_;
  const Grid& grid_;
  std::vector<Move> moves_;
  std::vector<char> known_;
  std::vector<SegmentOutage> profiles_;
};

// The number of outage levels of a limit in steps of h (1 when the limit is not tracked).
std::size_t level_count(double limit, double h) {
  if (!std::isfinite(limit) || limit <= 0.0) return 1;
  return static_cast<std::size_t>(std::floor(limit / h)) + 1;
}

std::size_t level_of(double used, double h, std::size_t count) {
  if (count == 1) return 0;
  return std::min(count - 1, static_cast<std::size_t>(used / h));
}

// The station serving p (least power distance among the disks containing it), or -1.
int serving_station(const Scenario& sc, const Vec2& p) {
  int best = -1;
  double best_power = kInf;
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    const Disk d = sc.disk(i);
    if (!d.contains(p)) continue;
    const double power = (p - d.center).squaredNorm() - d.radius * d.radius;
    if (power < best_power) {
      best_power = power;
      best = static_cast<int>(i);
    }
  }
  return best;
}

// The stations serving the covered waypoints in order, and a handover where that changes.
void fill_association(PlanResult& r, const Scenario& sc) {
  const std::vector<HandoverKind> kinds = classify_handovers(r.waypoints);
  for (std::size_t n = 0; n < r.waypoints.size(); ++n) {
    const int s = serving_station(sc, r.waypoints[n]);
    if (s < 0 || (!r.sequence.empty() && r.sequence.back() == s)) continue;
    if (!r.sequence.empty()) {
      const HandoverKind kind = n > 0 && n + 1 < r.waypoints.size() ? kinds[n - 1] : HandoverKind::NonTurning;
      r.handovers.push_back({r.waypoints[n], r.sequence.back(), s, kind});
    }
    r.sequence.push_back(s);
  }
}

}  // namespace

OutageDpPlanner::OutageDpPlanner(OutageDpOptions options) : options_(options) {
  if (!(options_.grid > 0.0) || !std::isfinite(options_.grid)) {
    std::ostringstream grid;
    grid << options_.grid;
    throw std::invalid_argument("outage-dp: grid must be > 0, got " + grid.str());
  }
  if (options_.neighbours != 8 && options_.neighbours != 16) {
    throw std::invalid_argument("outage-dp: neighbours must be 8 or 16, got " + std::to_string(options_.neighbours));
  }
}

PlanResult OutageDpPlanner::plan(const Scenario& sc) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = {};
  const geometry::DiskIndex index(sc.disks());
  const outage::OutageLengths limits = outage::outage_lengths(sc);
  const double h = options_.grid;
  // Each piece is tracked when it is limited more tightly than the total; the total when it is limited.
  const std::size_t run_levels = limits.max_piece < limits.total ? level_count(limits.max_piece, h) : 1;
  const std::size_t total_levels = level_count(limits.total, h);
  const std::size_t levels = run_levels * total_levels;

  PlanResult result;
  if (!index.covers(sc.start)) {
    result = infeasible_result(PlanStatus::StartUncovered, name());
  } else if (!index.covers(sc.goal)) {
    result = infeasible_result(PlanStatus::GoalUncovered, name());
  } else {
    const Grid grid = make_grid(sc, h, levels, options_.max_states);
    MoveProfiles moves(index, grid, grid_moves(options_.neighbours));
    const std::size_t n = grid.size();
    const std::size_t start = n;
    const std::size_t goal = n + 1;
    const double link_radius = h;  // every point has a grid point within h / sqrt(2)
    std::vector<int> goal_link(n, -1);
    std::vector<SegmentOutage> goal_profiles;
    for (std::size_t v : grid.near(sc.goal, link_radius)) {
      goal_link[v] = static_cast<int>(goal_profiles.size());
      goal_profiles.push_back(profile(index, grid.point(v), sc.goal));
    }
    stats_.grid_points = n;
    stats_.levels = levels;

    const std::size_t states = (n + 2) * levels;
    std::vector<double> dist(states, kInf);
    std::vector<outage_dp::OutageRun> runs(states);
    std::vector<std::int64_t> previous(states, -1);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    auto vertex_point = [&](std::size_t vertex) {
      return vertex == start ? sc.start : vertex == goal ? sc.goal : grid.point(vertex);
    };
    auto relax = [&](std::size_t from, std::size_t to_vertex, const SegmentOutage& s, double length) {
      OutageRun next;
      if (!advance_run(runs[from], s, limits.max_piece, limits.total, next)) return;
      const std::size_t state = to_vertex * levels + level_of(next.current, h, run_levels) * total_levels +
                                level_of(next.total, h, total_levels);
      const double d = dist[from] + length;
      if (!(d < dist[state])) return;
      dist[state] = d;
      runs[state] = next;
      previous[state] = static_cast<std::int64_t>(from);
      queue.push({d, state});
    };

    const std::size_t first = start * levels;
    dist[first] = 0.0;
    queue.push({0.0, first});
    std::int64_t reached = -1;
    while (!queue.empty()) {
      const auto [d, state] = queue.top();
      queue.pop();
      if (d > dist[state]) continue;
      ++stats_.states_settled;
      const std::size_t vertex = state / levels;
      if (vertex == goal) {
        reached = static_cast<std::int64_t>(state);
        break;
      }
      const Vec2 p = vertex_point(vertex);
      if (vertex == start) {
        for (std::size_t w : grid.near(sc.start, link_radius)) {
          relax(state, w, profile(index, sc.start, grid.point(w)), (grid.point(w) - sc.start).norm());
        }
        if ((sc.goal - sc.start).norm() <= link_radius) {
          relax(state, goal, profile(index, sc.start, sc.goal), (sc.goal - sc.start).norm());
        }
        continue;
      }
      const long i = static_cast<long>(vertex) % grid.nx;
      const long j = static_cast<long>(vertex) / grid.nx;
      for (std::size_t k = 0; k < moves.moves().size(); ++k) {
        const Move& m = moves.moves()[k];
        const long i2 = i + m.dx;
        const long j2 = j + m.dy;
        if (i2 < 0 || j2 < 0 || i2 >= grid.nx || j2 >= grid.ny) continue;
        const double length = h * std::hypot(static_cast<double>(m.dx), static_cast<double>(m.dy));
        relax(state, static_cast<std::size_t>(i2 + grid.nx * j2), moves.get(i, j, k), length);
      }
      if (goal_link[vertex] >= 0) {
        relax(state, goal, goal_profiles[static_cast<std::size_t>(goal_link[vertex])], (sc.goal - p).norm());
      }
    }

    if (reached < 0) {
      result = infeasible_result(PlanStatus::Disconnected, name());
    } else {
      result.method = name();
      result.status = PlanStatus::Planned;
      for (std::int64_t s = reached; s >= 0; s = previous[static_cast<std::size_t>(s)]) {
        result.waypoints.push_back(vertex_point(static_cast<std::size_t>(s) / levels));
      }
      std::reverse(result.waypoints.begin(), result.waypoints.end());
      result.length = polyline_length(result.waypoints);
      result.time = result.length / sc.uav.speed;
      fill_association(result, sc);
    }
  }
  if (result.feasible()) {
    result.outage = outage_report(sc.disks(), result.waypoints, sc.uav.speed, sc.outage);
  } else {
    result.outage = OutageReport{{}, 0.0, 0.0, sc.outage.max_duration_s, sc.outage.total_duration_s};
  }
  result.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace cellfly::core::outage_dp
