#include "cellfly/core/sequence_exact/dual_bound.hpp"

#include <limits>
#include <stdexcept>

#include "cellfly/geometry/dual_bound.hpp"

namespace cellfly::core::sequence_exact {

namespace {

// min over lens n (1-based, between legs n and n+1) of c . (u - start), rounded down.
double lens_minimum(const SequenceProblem& p, std::size_t n, const Vec2& c) {
  return geometry::lens_linear_minimum_lower(p.disks[n - 1], p.disks[n], c, p.start);
}

}  // namespace

double dual_lower_bound(const SequenceProblem& p, const std::vector<Vec2>& y) {
  const std::size_t legs = p.disks.size();
  if (y.size() != legs) throw std::invalid_argument("dual_lower_bound: one direction per leg is needed");
  if (legs == 0) return 0.0;
  return geometry::dual_lower_bound(p.start, p.goal, p.disks, y);
}

std::vector<Vec2> leg_directions(const SequenceProblem& p, const std::vector<Vec2>& points) {
  const std::size_t legs = p.disks.size();
  if (points.size() != legs + 1) throw std::invalid_argument("leg_directions: points u_0..u_N are needed");
  double scale = 0.0;
  for (std::size_t n = 1; n < points.size(); ++n) scale += (points[n] - points[n - 1]).norm();
  const double zero = 1e-13 * scale;
  std::vector<Vec2> y(legs, Vec2(0.0, 0.0));
  std::vector<char> has(legs, 0);
  for (std::size_t n = 0; n < legs; ++n) {
    const Vec2 d = points[n + 1] - points[n];
    const double len = d.norm();
    if (len > zero) {
      y[n] = d / len;
      has[n] = 1;
    }
  }
  // Runs of zero-length legs [a, b) (0-based leg indices).
  for (std::size_t a = 0; a < legs;) {
    if (has[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b < legs && !has[b]) ++b;
    const bool before = a > 0;
    const bool after = b < legs;
    if (before && after) {
      // Legs a..k-1 take y[a-1], legs k..b-1 take y[b]; only the lens where they switch
      // contributes, the lens between legs k-1 and k (1-based lens index k).
      std::size_t best_k = a;
      double best = -std::numeric_limits<double>::infinity();
      for (std::size_t k = a; k <= b; ++k) {
        const double v = lens_minimum(p, k, y[a - 1] - y[b]);
        if (v > best) {
          best = v;
          best_k = k;
        }
      }
      for (std::size_t n = a; n < b; ++n) y[n] = n < best_k ? y[a - 1] : y[b];
    } else if (before || after) {
      for (std::size_t n = a; n < b; ++n) y[n] = before ? y[a - 1] : y[b];
    }
    a = b;
  }
  return y;
}

}  // namespace cellfly::core::sequence_exact
