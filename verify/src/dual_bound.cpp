#include "cellfly/verify/dual_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cellfly/core/sequence_exact/dual_ascent.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"

namespace cellfly::verify {

namespace {

Vec2 into_unit_ball(const Vec2& v) {
  const double n = v.norm();
  return n > 1.0 ? Vec2(v / n) : v;
}

DualBound evaluate(const SequenceProblem& p, std::vector<Vec2> y) {
  DualBound out;
  out.lower_bound = core::sequence_exact::dual_lower_bound(p, y);
  out.initial_bound = out.lower_bound;
  out.y = std::move(y);
  return out;
}

}  // namespace

DualBound dual_lower_bound(const SequenceProblem& problem, const std::vector<Vec2>& y) {
  if (problem.disks.empty()) throw std::invalid_argument("dual_lower_bound: empty sequence");
  if (y.size() != problem.disks.size()) {
    throw std::invalid_argument("dual_lower_bound: y needs one vector per leg (N = number of disks)");
  }
  return evaluate(problem, y);
}

DualBound dual_bound_from_path(const SequenceProblem& problem, const std::vector<Vec2>& points,
                               const std::vector<Vec2>* hint, const DualBoundOptions& options) {
  const std::size_t n_legs = problem.disks.size();
  if (n_legs == 0) throw std::invalid_argument("dual_bound_from_path: empty sequence");
  if (points.size() != n_legs + 1) throw std::invalid_argument("dual_bound_from_path: a path needs N+1 points");
  if (hint != nullptr && hint->size() != n_legs) {
    throw std::invalid_argument("dual_bound_from_path: the hint needs one vector per leg");
  }
  const double upper = core::polyline_length(points);
  const double vanish = options.vanish_tolerance * std::max(upper, problem.disks.front().radius);

  std::vector<Vec2> y(n_legs, Vec2(0.0, 0.0));
  std::vector<char> free(n_legs, 0);
  int free_count = 0;
  for (std::size_t n = 0; n < n_legs; ++n) {
    const Vec2 d = points[n + 1] - points[n];
    const double len = d.norm();
    if (len > vanish) {
      y[n] = d / len;
    } else {
      free[n] = 1;
      ++free_count;
    }
  }
  // Starting values for vanished legs: the hint, else interpolation between known neighbours.
  for (std::size_t n = 0; n < n_legs; ++n) {
    if (!free[n]) continue;
    if (hint != nullptr) {
      y[n] = into_unit_ball((*hint)[n]);
      continue;
    }
    std::size_t lo = n;
    while (lo > 0 && free[lo]) --lo;
    std::size_t hi = n;
    while (hi + 1 < n_legs && free[hi]) ++hi;
    const bool has_lo = !free[lo];
    const bool has_hi = !free[hi];
    if (has_lo && has_hi) {
      const double s = static_cast<double>(n - lo) / static_cast<double>(hi - lo);
      y[n] = (1.0 - s) * y[lo] + s * y[hi];
    } else if (has_lo) {
      y[n] = y[lo];
    } else if (has_hi) {
      y[n] = y[hi];
    } else {
      const Vec2 d = problem.goal - problem.start;
      y[n] = d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2(0.0, 0.0);
    }
  }

  DualBound best = evaluate(problem, y);
  if (hint != nullptr) {
    // A solver's multipliers are a dual point in their own right (near-vanished legs of a
    // smoothed path have unreliable directions): keep whichever start is better.
    DualBound from_hint = evaluate(problem, *hint);
    if (from_hint.lower_bound > best.lower_bound) best = std::move(from_hint);
  }
  best.free_legs = free_count;
  const double initial = best.lower_bound;
  if (options.repair_all_legs) std::fill(free.begin(), free.end(), 1);
  const bool any_free = std::any_of(free.begin(), free.end(), [](char f) { return f != 0; });
  if (any_free && options.repair_steps > 0) {
    const core::sequence_exact::DualAscent ascent =
        core::sequence_exact::ascend_dual_bound(problem, best.y, upper, options.repair_steps, free);
    DualBound repaired = evaluate(problem, ascent.y);
    if (repaired.lower_bound > best.lower_bound) best = std::move(repaired);
    best.repair_steps = ascent.steps;
    best.free_legs = free_count;
  }
  best.initial_bound = initial;
  return best;
}

}  // namespace cellfly::verify
