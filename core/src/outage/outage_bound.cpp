// The bound: for every leg, |d_j| >= y_j . d_j - (|y_j| - 1)_+ |d_j|. Summed, the first terms
// telescope into y_M . goal - y_1 . start + sum_i (y_i - y_{i+1}) . x_i, each point term bounded
// below by its disk's minimum a . c - r |a|. The second terms are bounded above by leg length
// bounds L_j (a leg in one disk is at most that disk's diameter, a leg from a fixed point p at
// most |p - c| + r, an outage leg at most min(max_piece, the reach of its two disks)) and, for
// the outage legs together, by lambda * total + sum_k (|y_k| - 1 - lambda)_+ L_k for any
// lambda >= 0 (because sum_k |d_k| <= total). lambda is chosen in double arithmetic among the
// breakpoints of that piecewise linear function; any choice is valid.

#include "cellfly/core/outage/outage_bound.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cellfly::core::outage {

namespace {

using I = CGAL::Interval_nt<false>;  // rounding mode set once below (upward)

struct IV {
  I x;
  I y;
};

IV iv(const Vec2& p) { return {I(p.x()), I(p.y())}; }
IV sub(const IV& a, const IV& b) { return {a.x - b.x, a.y - b.y}; }
I dot(const IV& a, const IV& b) { return a.x * b.x + a.y * b.y; }
I norm(const IV& a) { return CGAL::sqrt(CGAL::square(a.x) + CGAL::square(a.y)); }
I positive_part(const I& v) { return I(std::max(0.0, v.inf()), std::max(0.0, v.sup())); }

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

double outage_lower_bound(const OutageSequenceProblem& p, const std::vector<Vec2>& y) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = p.disks.size();
  if (n == 0) throw std::invalid_argument("outage_lower_bound: empty sequence");
  const std::size_t legs = 2 * n - 1;
  if (y.size() != legs) throw std::invalid_argument("outage_lower_bound: one vector per leg is needed");
  if (!finite(p.start) || !finite(p.goal)) return -kInf;
  for (const Vec2& v : y) {
    if (!finite(v)) return -kInf;
  }
  const double max_piece = p.limits.max_piece;
  const double total = p.limits.total;
  if (std::isnan(max_piece) || std::isnan(total) || max_piece < 0.0 || total < 0.0) return -kInf;

  // lambda for the total limit, in double arithmetic: the breakpoint that minimises the
  // outage legs' penalty.
  double lambda = 0.0;
  if (std::isfinite(total) && n > 1) {
    std::vector<double> excess;
    for (std::size_t k = 1; k < n; ++k) excess.push_back(std::max(0.0, y[2 * k - 1].norm() - 1.0));
    auto penalty = [&](double l) {
      double sum = l * total;
      for (std::size_t k = 1; k < n; ++k) {
        const Disk& a = p.disks[k - 1];
        const Disk& b = p.disks[k];
        const double reach = std::min(max_piece, (a.center - b.center).norm() + a.radius + b.radius);
        sum += std::max(0.0, excess[k - 1] - l) * reach;
      }
      return sum;
    };
    double best = penalty(0.0);
    for (double l : excess) {
      const double v = penalty(l);
      if (v < best) {
        best = v;
        lambda = l;
      }
    }
  }

  CGAL::Protect_FPU_rounding<true> upward;
  const IV s = iv(p.start);
  auto point_disk = [&](std::size_t i) { return p.disks[i / 2]; };
  const std::size_t last = legs;                     // the goal is point `legs`
  I sum = dot(iv(y[legs - 1]), sub(iv(p.goal), s));  // y_M . (goal - start); the start is the origin
  for (std::size_t i = 1; i < last; ++i) {
    const Disk d = point_disk(i);
    const IV a = sub(iv(y[i - 1]), iv(y[i]));  // y_i - y_{i+1}, legs 1-based
    sum += dot(a, sub(iv(d.center), s)) - I(d.radius) * norm(a);
  }
  I penalty(0.0);
  for (std::size_t j = 1; j <= legs; ++j) {
    const I excess = positive_part(norm(iv(y[j - 1])) - I(1.0));
    if (excess.sup() == 0.0) continue;
    if (j % 2 == 0) {
      const Disk& a = p.disks[j / 2 - 1];
      const Disk& b = p.disks[j / 2];
      I reach = norm(sub(iv(a.center), iv(b.center))) + I(a.radius) + I(b.radius);
      if (std::isfinite(max_piece) && max_piece < reach.sup()) reach = I(max_piece);
      penalty += positive_part(excess - I(lambda)) * reach;
    } else {
      const Disk d = p.disks[(j - 1) / 2];
      I reach;
      if (legs == 1) {
        reach = norm(sub(iv(p.goal), s));
      } else if (j == 1) {
        reach = norm(sub(iv(d.center), s)) + I(d.radius);
      } else if (j == legs) {
        reach = norm(sub(iv(d.center), iv(p.goal))) + I(d.radius);
      } else {
        reach = I(2.0) * I(d.radius);
      }
      penalty += excess * reach;
    }
  }
  if (lambda > 0.0) penalty += I(lambda) * I(total);
  return (sum - penalty).inf();
}

}  // namespace cellfly::core::outage
