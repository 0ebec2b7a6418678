#include "cellfly/core/energy/scalar_minimum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace cellfly::core {

double find_root(const std::function<double(double)>& g, double a, double b, double tolerance) {
  double fa = g(a);
  double fb = g(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if ((fa > 0.0) == (fb > 0.0)) throw std::invalid_argument("find_root: the interval does not bracket a sign change");
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double c = b;
  double fc = fb;
  double d = b - a;
  double e = d;
  for (int iter = 0; iter < 300; ++iter) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * eps * std::abs(b) + 0.5 * tolerance;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0.0) return b;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      // Inverse quadratic interpolation (secant when only two points are distinct).
      const double s = fb / fa;
      double p = 0.0;
      double q = 0.0;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : std::copysign(tol1, xm);
    fb = g(b);
  }
  return b;
}

ScalarMinimum minimise_smooth(const std::function<double(double)>& f, const std::function<double(double)>& df,
                              double lo, double hi, const ScalarMinimumOptions& o) {
  if (!(lo <= hi)) throw std::invalid_argument("minimise_smooth: empty interval");
  if (lo == hi) return {lo, f(lo)};
  const int n = std::max(o.scan_points, 3);
  std::vector<double> xs(static_cast<std::size_t>(n));
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double x = i == n - 1 ? hi : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    xs[static_cast<std::size_t>(i)] = x;
    const double v = f(x);
    if (v < best_value) {
      best_value = v;
      best = i;
    }
  }
  const double left = xs[static_cast<std::size_t>(std::max(best - 1, 0))];
  const double right = xs[static_cast<std::size_t>(std::min(best + 1, n - 1))];
  const double d_left = df(left);
  const double d_right = df(right);
  if (best == 0 && d_left > 0.0) return {lo, f(lo)};
  if (best == n - 1 && d_right < 0.0) return {hi, f(hi)};
  if (d_left <= 0.0 && d_right >= 0.0) {
    const double x = find_root(df, left, right, o.x_tolerance);
    return {x, f(x)};
  }
  // A minimum narrower than the grid: keep the best grid point.
  return {xs[static_cast<std::size_t>(best)], best_value};
}

}  // namespace cellfly::core
