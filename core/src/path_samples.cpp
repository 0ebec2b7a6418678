#include "cellfly/core/path_samples.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cellfly::core {

namespace {

constexpr double kMaxSamples = 1e7;

int least_power_distance_station(const Scenario& sc, const Vec2& p) {
  int best = -1;
  double best_power = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    const Station& s = sc.stations[i];
    const double power = (p - s.position).squaredNorm() - s.radius * s.radius;
    if (power < best_power) {
      best_power = power;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

std::vector<PathSample> sample_path(const Scenario& sc, const PlanResult& plan, double speed, double dt) {
  if (!plan.feasible() || plan.waypoints.empty())
    throw std::invalid_argument("no path to sample: the plan is infeasible");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("the sampling step dt must be positive");
  if (!(speed > 0.0) || !std::isfinite(speed)) throw std::invalid_argument("the speed must be positive");
  const std::vector<Vec2>& w = plan.waypoints;
  const bool one_leg_per_station = plan.sequence.size() + 1 == w.size();
  std::vector<double> ends;  // arc length at the end of each leg
  double total = 0.0;
  for (std::size_t n = 0; n + 1 < w.size(); ++n) ends.push_back(total += (w[n + 1] - w[n]).norm());
  const double duration = total / speed;
  if (duration / dt > kMaxSamples) {
    throw std::invalid_argument("--dt is too small: the flight of " + std::to_string(duration) +
                                " s would give more than 10,000,000 samples");
  }
  std::size_t leg = 0;  // samples come in order of arc length: the leg only moves forward
  auto at = [&](double s) {
    PathSample out;
    while (leg + 1 < ends.size() && s >= ends[leg]) ++leg;
    if (ends.empty()) {
      out.point = w.front();
    } else {
      const double begin = leg == 0 ? 0.0 : ends[leg - 1];
      const double length = ends[leg] - begin;
      const double f = length > 0.0 ? std::min(1.0, std::max(0.0, (s - begin) / length)) : 0.0;
      out.point = w[leg] + f * (w[leg + 1] - w[leg]);
    }
    out.station = one_leg_per_station && !plan.sequence.empty() ? plan.sequence[leg]
                                                                : least_power_distance_station(sc, out.point);
    out.distance = (out.point - sc.stations[static_cast<std::size_t>(out.station)].position).norm();
    return out;
  };
  std::vector<PathSample> samples;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t >= duration) break;
    PathSample p = at(t * speed);
    p.t = t;
    samples.push_back(p);
  }
  PathSample goal = at(total);
  goal.point = w.back();
  goal.distance = (goal.point - sc.stations[static_cast<std::size_t>(goal.station)].position).norm();
  goal.t = duration;
  samples.push_back(goal);
  return samples;
}

}  // namespace cellfly::core
