#pragma once

// The exact sign of a polynomial in input doubles, in three stages: double arithmetic with a
// bound on its rounding, then interval arithmetic under upward rounding, then exact CGAL::Mpzf.
// Internal to the decomposition (its translation units see CGAL; the public headers do not).

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <cmath>

namespace cellfly::geometry::exact_sign {

// A bound on the magnitudes a polynomial's evaluation passes through: every operation on the
// absolute values, with subtraction as addition. Evaluated in double, a polynomial of a dozen
// operations errs by less than 1e-13 of this. The double value is carried along in the same pass.
struct Magnitude {
  double value = 0.0;
  double v = 0.0;
  explicit Magnitude(double x = 0.0) : value(x), v(std::abs(x)) {}
  Magnitude(double x, double m) : value(x), v(m) {}
  friend Magnitude operator+(Magnitude a, Magnitude b) { return {a.value + b.value, a.v + b.v}; }
  friend Magnitude operator-(Magnitude a, Magnitude b) { return {a.value - b.value, a.v + b.v}; }
  friend Magnitude operator*(Magnitude a, Magnitude b) { return {a.value * b.value, a.v * b.v}; }
};

// x - y in NT. The magnitude bound starts from the rounded difference itself rather than from
// |x| + |y|: the subtraction's relative error is one more operation's, which the bound's
// factor covers, and far from the origin |x| + |y| would swamp every local difference.
template <class NT>
NT difference(double x, double y) {
  return NT(x) - NT(y);
}
template <>
inline Magnitude difference<Magnitude>(double x, double y) {
  return Magnitude(x - y);
}

// The sign of a polynomial fn(NT) in the input doubles: double arithmetic where it decides
// (|value| above 1e-13 of the magnitude bound), else intervals, else exact (Mpzf).
template <class Fn>
int polynomial_sign(const Fn& fn) {
  const Magnitude m = fn(Magnitude(0.0));
  const double value = m.value;
  const double bound = 1e-13 * m.v;
  if (std::isfinite(bound) && bound > 1e-290) {
    if (value > bound) return 1;
    if (value < -bound) return -1;
  }
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const CGAL::Interval_nt_advanced v = fn(CGAL::Interval_nt_advanced(0));
    if (v.inf() > 0.0) return 1;
    if (v.sup() < 0.0) return -1;
  }
  return CGAL::sign(fn(CGAL::Mpzf(0)));
}

}  // namespace cellfly::geometry::exact_sign
