#include "cellfly/core/paper/prefix_bound.hpp"

#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::paper {

namespace {

Vec2 unit_or_zero(const Vec2& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec2(v / n) : Vec2(0.0, 0.0);
}

}  // namespace

double prefix_lower_bound(const SequenceProblem& prefix, const std::vector<Vec2>& points) {
  // |d| >= y . d for |y| <= 1, summed over legs and regrouped by handover point:
  // sum_n |u_n - u_{n-1}| >= y_K . goal - y_1 . start + sum_n (y_n - y_{n+1}) . u_n
  // >= ... + sum_n min over lens n of (y_n - y_{n+1}) . u.
  const std::size_t k = prefix.disks.size();
  std::vector<Vec2> y(k);
  for (std::size_t n = 0; n + 1 < k; ++n) y[n] = unit_or_zero(points[n + 1] - points[n]);
  y[k - 1] = unit_or_zero(prefix.goal - points[k - 1]);
  double bound = y[k - 1].dot(prefix.goal) - y[0].dot(prefix.start);
  for (std::size_t n = 0; n + 1 < k; ++n) {
    const geometry::Lens lens{prefix.disks[n], prefix.disks[n + 1]};
    const Vec2 c = y[n] - y[n + 1];
    bound += c.dot(lens.minimise_linear(c));
  }
  return bound;
}

}  // namespace cellfly::core::paper
