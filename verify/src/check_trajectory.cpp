#include "cellfly/verify/check_trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/exact_coverage.hpp"
#include "cellfly/geometry/length_bounds.hpp"
#include "cellfly/verify/bound_over_sequences.hpp"

namespace cellfly::verify {

namespace {

using core::Disk;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Disk> enlarged(const std::vector<Disk>& disks) {
  std::vector<Disk> out = disks;
  for (Disk& d : out) d.radius += 1e-3 + 1e-6 * d.radius;
  return out;
}

// Along p + s (q - p) the power distance to disk k is |q - p|^2 s^2 + beta s + alpha; the
// quadratic term is common, so the serving station follows the lower envelope of the lines.
struct Line {
  int station;
  double alpha;
  double beta;
};

// The envelope's pieces on [0, 1]: (start parameter, station), in order.
std::vector<std::pair<double, int>> envelope(const std::vector<Line>& lines) {
  std::vector<std::pair<double, int>> out;
  if (lines.empty()) return out;
  std::size_t cur = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const Line& a = lines[k];
    const Line& b = lines[cur];
    if (a.alpha < b.alpha || (a.alpha == b.alpha && a.beta < b.beta)) cur = k;
  }
  double s = 0.0;
  out.emplace_back(0.0, lines[cur].station);
  for (std::size_t guard = 0; guard < lines.size(); ++guard) {
    const Line& c = lines[cur];
    double best_s = kInf;
    std::size_t best = cur;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const Line& l = lines[k];
      const double drop = c.beta - l.beta;
      if (!(drop > 0.0)) continue;
      const double at = std::max(s, (l.alpha - c.alpha) / drop);
      if (at < best_s || (at == best_s && l.beta < lines[best].beta)) {
        best_s = at;
        best = k;
      }
    }
    if (best == cur || best_s >= 1.0) break;
    cur = best;
    s = best_s;
    if (out.back().first == s) {
      out.back().second = lines[cur].station;
    } else {
      out.emplace_back(s, lines[cur].station);
    }
  }
  return out;
}

int station_at(const std::vector<std::pair<double, int>>& env, double s) {
  int st = env.empty() ? -1 : env.front().second;
  for (const auto& [at, k] : env) {
    if (at <= s) st = k;
  }
  return st;
}

std::string point_text(const Vec2& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

void validate(const core::Scenario& sc, const Trajectory& t) {
  if (t.waypoints.size() < 2) throw std::invalid_argument("a trajectory needs at least 2 waypoints");
  for (std::size_t i = 0; i < t.waypoints.size(); ++i) {
    if (!std::isfinite(t.waypoints[i].x()) || !std::isfinite(t.waypoints[i].y())) {
      throw std::invalid_argument("waypoints[" + std::to_string(i) + "] is not finite");
    }
  }
  for (std::size_t i = 0; i < t.sequence.size(); ++i) {
    if (t.sequence[i] < 0 || static_cast<std::size_t>(t.sequence[i]) >= sc.stations.size()) {
      throw std::invalid_argument("sequence[" + std::to_string(i) + "] is not a station of the scenario");
    }
  }
  if (!t.times.empty()) {
    if (t.times.size() != t.waypoints.size()) {
      throw std::invalid_argument("times has " + std::to_string(t.times.size()) + " values for " +
                                  std::to_string(t.waypoints.size()) + " waypoints");
    }
    for (std::size_t i = 0; i < t.times.size(); ++i) {
      if (!std::isfinite(t.times[i])) throw std::invalid_argument("times[" + std::to_string(i) + "] is not finite");
      if (i > 0 && t.times[i] < t.times[i - 1]) {
        throw std::invalid_argument("times[" + std::to_string(i) + "] is earlier than times[" + std::to_string(i - 1) +
                                    "]");
      }
    }
  }
}

// Every disk that meets pq, and some more: the enlarged disks' index queried on pieces of pq
// no longer than 1e4 times the least radius. Enlarged by delta >= 1 mm + 1e-6 R, a disk that
// touches pq holds a chord of it of half-length >= sqrt(2 R delta) >= 1.4e-3 R, while the double
// query's chord ends err by about eps |m|^2 / (chord) with |m| <= piece + R <= 1.0001e4 R: under
// 1e-5 R, so the query cannot lose it (docs/verification.md section 10).
std::vector<int> candidate_disks(const PreparedNetwork& net, const Vec2& p, const Vec2& q) {
  const double length = (q - p).norm();
  if (!(length > net.max_query_length())) return net.candidates().disks_meeting_segment(p, q);
  const auto pieces = static_cast<std::size_t>(std::ceil(length / net.max_query_length()));
  std::vector<int> out;
  Vec2 a = p;
  for (std::size_t i = 1; i <= pieces; ++i) {
    const Vec2 b = i == pieces ? q : Vec2(p + (static_cast<double>(i) / static_cast<double>(pieces)) * (q - p));
    for (int k : net.candidates().disks_meeting_segment(a, b)) out.push_back(k);
    a = b;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The verdict's tolerance on the bracket of the optimum, as verify's (VerifyOptions).
constexpr double kOptimalityTolerance = 1e-9;

// Whether every segment of the polyline lies in the union of the closed disks, decided exactly.
bool polyline_covered(const PreparedNetwork& net, const std::vector<Vec2>& points) {
  std::vector<Disk> near;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    near.clear();
    for (int k : candidate_disks(net, points[i], points[i + 1]))
      near.push_back(net.disks()[static_cast<std::size_t>(k)]);
    if (!geometry::exact_segment_coverage(points[i], points[i + 1], near).uncovered.empty()) return false;
  }
  return true;
}

}  // namespace

PreparedNetwork::PreparedNetwork(const core::Scenario& scenario)
    : disks_(scenario.disks()),
      index_(disks_),
      candidates_(enlarged(disks_)),
      network_(std::make_unique<core::global::GlobalNetwork>(scenario)) {
  double least = std::numeric_limits<double>::infinity();
  for (const Disk& d : disks_) least = std::min(least, d.radius);
  max_query_length_ = 1e4 * least;
}

TrajectoryCheck check_trajectory(const core::Scenario& scenario, const Trajectory& trajectory) {
  validate(scenario, trajectory);
  const PreparedNetwork network(scenario);
  return check_trajectory(network, scenario, trajectory);
}

TrajectoryCheck check_trajectory(const PreparedNetwork& network, const core::Scenario& scenario,
                                 const Trajectory& trajectory) {
  core::global::QueryWorkspace workspace(network.network());
  return check_trajectory(network, workspace, scenario, trajectory);
}

TrajectoryCheck check_trajectory(const PreparedNetwork& net, core::global::QueryWorkspace& workspace,
                                 const core::Scenario& sc, const Trajectory& traj) {
  validate(sc, traj);
  const auto t0 = std::chrono::steady_clock::now();
  TrajectoryCheck out;
  const std::vector<Vec2>& w = traj.waypoints;
  const std::vector<Disk>& disks = net.disks();
  out.length = core::polyline_length(w);
  out.length_bounds = geometry::polyline_length_bounds(w);
  if (w.front() != sc.start)
    out.warnings.push_back("the first waypoint " + point_text(w.front()) + " is not the scenario's start " +
                           point_text(sc.start));
  if (w.back() != sc.goal)
    out.warnings.push_back("the last waypoint " + point_text(w.back()) + " is not the scenario's goal " +
                           point_text(sc.goal));

  bool equal_radii = true;
  for (const Disk& d : disks) equal_radii = equal_radii && d.radius == disks.front().radius;

  double margin = kInf;
  std::vector<Disk> near;
  std::vector<Line> lines;
  bool open_stretch = false;  // the last stretch reaches the end of the previous segment, closed
  out.feasible = true;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Vec2 p = w[i];
    const Vec2 q = w[i + 1];
    const Vec2 d = q - p;
    std::vector<int> cand = candidate_disks(net, p, q);
    if (cand.empty() && !disks.empty()) {
      // No disk meets pq: any disk bounds the violation, a near one well. Cross-shaped probes
      // about the midpoint, doubling in size, find one (whole network scanned as a last resort).
      const Vec2 mid = 0.5 * (p + q);
      for (double reach = d.norm() + 1.0; cand.empty() && reach < 1e10; reach *= 2.0) {
        for (const Vec2& dir :
             {Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(M_SQRT1_2, M_SQRT1_2), Vec2(M_SQRT1_2, -M_SQRT1_2)}) {
          for (int k : net.candidates().disks_meeting_segment(mid - reach * dir, mid + reach * dir)) cand.push_back(k);
        }
      }
      if (cand.empty()) {
        std::size_t best = 0;
        double best_d = kInf;
        for (std::size_t k = 0; k < disks.size(); ++k) {
          const double e = (mid - disks[k].center).norm() - disks[k].radius;
          if (e < best_d) {
            best_d = e;
            best = k;
          }
        }
        cand.push_back(static_cast<int>(best));
      }
    }
    near.clear();
    lines.clear();
    for (int k : cand) {
      const Disk& disk = disks[static_cast<std::size_t>(k)];
      near.push_back(disk);
      const Vec2 m = p - disk.center;
      lines.push_back({k, m.squaredNorm() - disk.radius * disk.radius, 2.0 * d.dot(m)});
    }
    const geometry::SegmentCoverage cov = geometry::exact_segment_coverage(p, q, near);
    const double seg_len = d.norm();

    // Uncovered stretches, merged across waypoints.
    for (const geometry::UncoveredPiece& piece : cov.uncovered) {
      const Vec2 a = piece.lo == 0.0 ? p : Vec2(p + piece.lo * d);
      const Vec2 b = piece.hi == 1.0 ? q : Vec2(p + piece.hi * d);
      const double len = (piece.hi - piece.lo) * seg_len;
      if (open_stretch && piece.lo_closed && !out.uncovered.empty()) {
        UncoveredStretch& s = out.uncovered.back();
        s.to = b;
        if (s.points.back() != p) s.points.push_back(p);
        if (b != p) s.points.push_back(b);
        s.length += len;
        s.max_violation_m = std::max(s.max_violation_m, piece.max_violation_m);
      } else {
        out.uncovered.push_back({a, b, len, piece.max_violation_m, i, {a, b}});
      }
      out.uncovered_length += len;
      out.max_violation_m = std::max(out.max_violation_m, piece.max_violation_m);
    }
    open_stretch = !cov.uncovered.empty() && cov.uncovered.back().hi_closed;
    out.feasible = out.feasible && cov.covered;

    // Legs: split at the envelope's switches and the uncovered pieces' ends.
    const auto env = envelope(lines);
    std::vector<double> cuts{0.0, 1.0};
    for (const auto& e : env) cuts.push_back(e.first);
    for (const geometry::UncoveredPiece& piece : cov.uncovered) {
      cuts.push_back(piece.lo);
      cuts.push_back(piece.hi);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    auto margin_at = [&](double s) {
      const Vec2 x = p + s * d;
      double g = -kInf;
      for (const Disk& disk : near) g = std::max(g, disk.radius - (x - disk.center).norm());
      return g;
    };
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double lo = cuts[c];
      const double hi = cuts[c + 1];
      margin = std::min({margin, margin_at(lo), margin_at(hi)});
      if (!equal_radii) {
        for (int j = 1; j < 8; ++j) margin = std::min(margin, margin_at(lo + (hi - lo) * j / 8.0));
      }
      const double mid = 0.5 * (lo + hi);
      bool uncovered = false;
      for (const geometry::UncoveredPiece& piece : cov.uncovered)
        uncovered = uncovered || (piece.lo <= mid && mid <= piece.hi);
      const int station = uncovered ? -1 : station_at(env, mid);
      const Vec2 a = lo == 0.0 ? p : Vec2(p + lo * d);
      const Vec2 b = hi == 1.0 ? q : Vec2(p + hi * d);
      const double len = (hi - lo) * seg_len;
      if (!out.legs.empty() && out.legs.back().station == station) {
        out.legs.back().to = b;
        out.legs.back().length += len;
      } else {
        out.legs.push_back({station, a, b, len});
      }
    }
    if (seg_len == 0.0) margin = std::min(margin, margin_at(0.0));
  }
  // A zero-length leg between two uncovered ones (a tangency touched) is dropped from the legs.
  std::vector<ServedLeg> legs;
  for (const ServedLeg& leg : out.legs) {
    if (!legs.empty() && legs.back().station == leg.station) {
      legs.back().to = leg.to;
      legs.back().length += leg.length;
    } else if (leg.length == 0.0 && out.legs.size() > 1) {
      continue;
    } else {
      legs.push_back(leg);
    }
  }
  out.legs = std::move(legs);
  for (std::size_t k = 1; k < out.legs.size(); ++k) {
    if (out.legs[k - 1].station >= 0 && out.legs[k].station >= 0) {
      out.handovers.push_back({out.legs[k].from, out.legs[k - 1].station, out.legs[k].station});
    }
  }
  out.min_margin_m = margin;
  if (!out.uncovered.empty()) out.first_uncovered = out.uncovered.front().from;

  // The optimum between the same end points.
  const core::PlanResult opt = net.network().query(w.front(), w.back(), workspace);
  out.optimum_status = std::string(core::to_string(opt.status));
  if (opt.feasible()) {
    OptimumCheck best;
    best.length = opt.length;
    best.waypoints = opt.waypoints;
    best.sequence = opt.sequence;
    best.upper_bound = geometry::polyline_length_bounds(opt.waypoints)[1];
    best.feasible = polyline_covered(net, opt.waypoints);
    core::Scenario between = sc;
    between.start = w.front();
    between.goal = w.back();
    // The upper bound narrows the search to the stations a path that short can reach; it is a
    // proved bound on the optimum only when the path is exactly inside the coverage.
    const std::optional<double> reach = best.feasible ? std::optional<double>(best.upper_bound) : std::nullopt;
    const SequencesBound bound = lower_bound_over_sequences(between, {}, {opt.sequence}, reach);
    best.lower_bound = bound.lower_bound;
    best.lower_bound_note = bound.note;
    best.proved =
        best.feasible && bound.lower_bound &&
        std::nextafter(best.upper_bound - *bound.lower_bound, kInf) <= kOptimalityTolerance * best.upper_bound;
    out.optimum = std::move(best);
    if (opt.length > 0.0) out.gap = (out.length - opt.length) / opt.length;
  }

  // The user's own sequence.
  if (!traj.sequence.empty()) {
    core::SequenceProblem problem;
    problem.start = w.front();
    problem.goal = w.back();
    for (int k : traj.sequence) problem.disks.push_back(disks[static_cast<std::size_t>(k)]);
    try {
      const core::sequence_exact::SequenceOptimum so = core::sequence_exact::solve_sequence_exactly(problem);
      out.sequence_optimum = SequenceOptimumCheck{so.length, so.lower_bound, so.length, so.certified, so.points};
    } catch (const std::invalid_argument& e) {
      out.warnings.push_back(std::string("the given sequence admits no path between the end points: ") + e.what());
    }
    std::vector<int> served;
    for (const ServedLeg& leg : out.legs) {
      if (leg.station >= 0 && (served.empty() || served.back() != leg.station)) served.push_back(leg.station);
    }
    if (served != traj.sequence) {
      out.warnings.push_back("the given sequence differs from the path's nearest-station association");
    }
  }

  if (!traj.times.empty()) {
    out.duration_s = traj.times.back() - traj.times.front();
    double vmax = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double len = (w[i] - w[i - 1]).norm();
      const double dt = traj.times[i] - traj.times[i - 1];
      if (len > 0.0) vmax = std::max(vmax, dt > 0.0 ? len / dt : kInf);
    }
    out.max_speed = vmax;
    if (vmax > sc.uav.max_speed) {
      std::ostringstream os;
      os << "the times need " << vmax << " m/s, above the UAV's max_speed " << sc.uav.max_speed << " m/s";
      out.warnings.push_back(os.str());
    }
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace cellfly::verify
