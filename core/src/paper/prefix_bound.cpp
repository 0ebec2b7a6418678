#include "cellfly/core/paper/prefix_bound.hpp"

#include <algorithm>

#include "cellfly/geometry/prepared_lens.hpp"

namespace cellfly::core::paper {

namespace {

Vec2 unit_or_zero(const Vec2& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec2(v / n) : Vec2(0.0, 0.0);
}

Vec2 into_unit_ball(const Vec2& v) {
  const double n = v.norm();
  return n > 1.0 ? Vec2(v / n) : v;
}

// Supergradient steps on the dual (Polyak's rule, aiming at the primal length) repair y
// where legs vanish and the iteration's directions say nothing.
constexpr int kRepairSteps = 100;

}  // namespace

double prefix_lower_bound(const SequenceProblem& prefix, const std::vector<Vec2>& points) {
  // |d| >= y . d for |y| <= 1, summed over legs and regrouped by handover point:
  // sum_n |u_n - u_{n-1}| >= y_K . goal - y_1 . start + sum_n (y_n - y_{n+1}) . u_n
  // >= ... + sum_n min over lens n of (y_n - y_{n+1}) . u.   Valid for every such y.
  const std::size_t k = prefix.disks.size();
  std::vector<geometry::PreparedLens> lenses;
  lenses.reserve(k > 0 ? k - 1 : 0);
  for (std::size_t n = 0; n + 1 < k; ++n) lenses.emplace_back(prefix.disks[n], prefix.disks[n + 1]);

  std::vector<Vec2> y(k);
  for (std::size_t n = 0; n + 1 < k; ++n) y[n] = unit_or_zero(points[n + 1] - points[n]);
  y[k - 1] = unit_or_zero(prefix.goal - points[k - 1]);
  double primal = (prefix.goal - points[k - 1]).norm();
  for (std::size_t n = 0; n + 1 < k; ++n) primal += (points[n + 1] - points[n]).norm();

  std::vector<Vec2> support(k + 1);  // minimisers: start, lens points, goal
  support.front() = prefix.start;
  support.back() = prefix.goal;
  auto evaluate = [&] {
    double bound = y[k - 1].dot(prefix.goal) - y[0].dot(prefix.start);
    for (std::size_t n = 0; n + 1 < k; ++n) {
      const Vec2 c = y[n] - y[n + 1];
      support[n + 1] = lenses[n].minimise_linear(c);
      bound += c.dot(support[n + 1]);
    }
    return bound;
  };

  double best = evaluate();
  for (int step = 0; step < kRepairSteps; ++step) {
    const double gap = primal - best;
    if (gap <= 1e-12 * primal) break;
    // d LB / d y_n = support_{n+1} - support_n (the leg between the lens minimisers).
    double norm2 = 0.0;
    for (std::size_t n = 0; n < k; ++n) norm2 += (support[n + 1] - support[n]).squaredNorm();
    if (norm2 <= 0.0) break;
    const double t = gap / norm2;
    for (std::size_t n = 0; n < k; ++n) y[n] = into_unit_ball(y[n] + t * (support[n + 1] - support[n]));
    best = std::max(best, evaluate());
  }
  // y = the unit start -> goal direction on every leg gives the straight-line bound.
  return std::max(best, (prefix.goal - prefix.start).norm());
}

}  // namespace cellfly::core::paper
