#include "cellfly/core/sequence_exact/dual_ascent.hpp"

#include <stdexcept>

#include "cellfly/geometry/prepared_lens.hpp"

namespace cellfly::core::sequence_exact {

namespace {

Vec2 into_unit_disk(const Vec2& v) {
  const double n = v.norm();
  return n > 1.0 ? Vec2(v / n) : v;
}

// LB(y) with its minimisers, relative to the start: the bound is translation invariant and
// small coordinates keep the products accurate far from the origin.
class DualFunction {
 public:
  explicit DualFunction(const SequenceProblem& p) : start_(p.start), goal_(p.goal - p.start) {
    lenses_.reserve(p.disks.size() - 1);
    for (std::size_t n = 0; n + 1 < p.disks.size(); ++n) {
      lenses_.emplace_back(geometry::Disk{p.disks[n].center - p.start, p.disks[n].radius},
                           geometry::Disk{p.disks[n + 1].center - p.start, p.disks[n + 1].radius});
    }
  }

  double operator()(const std::vector<Vec2>& y, std::vector<Vec2>& minimisers) const {
    double bound = y.back().dot(goal_);
    minimisers.resize(lenses_.size());
    for (std::size_t n = 0; n < lenses_.size(); ++n) {
      const Vec2 c = y[n] - y[n + 1];
      const Vec2 w = lenses_[n].minimise_linear(c);
      bound += c.dot(w);
      minimisers[n] = w;
    }
    return bound;
  }

  // Leg n of the minimisers' path (start, w_1..w_{N-1}, goal), in the local frame.
  [[nodiscard]] Vec2 leg(const std::vector<Vec2>& minimisers, std::size_t n) const {
    const Vec2 from = n == 0 ? Vec2(0.0, 0.0) : minimisers[n - 1];
    const Vec2 to = n == minimisers.size() ? goal_ : minimisers[n];
    return to - from;
  }

  [[nodiscard]] const Vec2& start() const { return start_; }

 private:
  Vec2 start_;
  Vec2 goal_;
  std::vector<geometry::PreparedLens> lenses_;
};

}  // namespace

DualAscent ascend_dual_bound(const SequenceProblem& problem, std::vector<Vec2> y, double target, int max_steps,
                             const std::vector<char>& movable) {
  const std::size_t legs = problem.disks.size();
  if (legs == 0) throw std::invalid_argument("ascend_dual_bound: empty sequence");
  if (y.size() != legs) throw std::invalid_argument("ascend_dual_bound: one y per leg is needed");
  if (!movable.empty() && movable.size() != legs) throw std::invalid_argument("ascend_dual_bound: one flag per leg");
  const DualFunction lb(problem);
  for (Vec2& v : y) v = into_unit_disk(v);

  DualAscent best;
  best.bound = lb(y, best.minimisers);
  best.y = y;
  std::vector<Vec2> minimisers = best.minimisers;
  double current = best.bound;
  for (int step = 0; step < max_steps; ++step) {
    const double gap = target - current;
    if (gap <= 1e-13 * std::max(1.0, target)) break;
    double norm2 = 0.0;
    for (std::size_t n = 0; n < legs; ++n) {
      if (movable.empty() || movable[n]) norm2 += lb.leg(minimisers, n).squaredNorm();
    }
    if (norm2 <= 0.0) break;  // the movable y are optimal for these minimisers
    const double t = gap / norm2;
    for (std::size_t n = 0; n < legs; ++n) {
      if (movable.empty() || movable[n]) y[n] = into_unit_disk(y[n] + t * lb.leg(minimisers, n));
    }
    current = lb(y, minimisers);
    best.steps = step + 1;
    if (current > best.bound) {
      best.bound = current;
      best.y = y;
      best.minimisers = minimisers;
    }
  }
  for (Vec2& w : best.minimisers) w += lb.start();
  return best;
}

}  // namespace cellfly::core::sequence_exact
