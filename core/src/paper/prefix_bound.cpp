#include "cellfly/core/paper/prefix_bound.hpp"

#include <algorithm>

#include "cellfly/core/sequence_exact/dual_ascent.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"

namespace cellfly::core::paper {

namespace {

Vec2 unit_or_zero(const Vec2& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec2(v / n) : Vec2(0.0, 0.0);
}

// Supergradient steps on the dual repair y where legs vanish and the iteration's directions
// say nothing.
constexpr int kRepairSteps = 100;

}  // namespace

double prefix_lower_bound(const SequenceProblem& prefix, const std::vector<Vec2>& points) {
  // The dual bound involves only the lenses between consecutive disks, never the last disk
  // itself: with the real goal it bounds every path that passes the prefix's lenses in order.
  const std::size_t k = prefix.disks.size();
  std::vector<Vec2> y(k);
  for (std::size_t n = 0; n + 1 < k; ++n) y[n] = unit_or_zero(points[n + 1] - points[n]);
  y[k - 1] = unit_or_zero(prefix.goal - points[k - 1]);
  double primal = (prefix.goal - points[k - 1]).norm();
  for (std::size_t n = 0; n + 1 < k; ++n) primal += (points[n + 1] - points[n]).norm();
  // The ascent steers in double arithmetic; its best y is evaluated again with directed rounding.
  const std::vector<Vec2> best = sequence_exact::ascend_dual_bound(prefix, std::move(y), primal, kRepairSteps).y;
  const double bound = sequence_exact::dual_lower_bound(prefix, best);
  // y = the unit start -> goal direction on every leg gives the straight-line bound.
  const std::vector<Vec2> straight(k, unit_or_zero(prefix.goal - prefix.start));
  return std::max(bound, sequence_exact::dual_lower_bound(prefix, straight));
}

}  // namespace cellfly::core::paper
