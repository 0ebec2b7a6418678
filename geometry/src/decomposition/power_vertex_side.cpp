// Whether the power vertex of three disks lies inside, on or outside them, decided exactly on
// the input doubles.
#include "power_vertex_side.hpp"

#include <array>

#include "polynomial_sign.hpp"

namespace cellfly::geometry {

namespace {

using exact_sign::difference;

// 4 |power of the power vertex of (a, b, c)|^2-scaled: |N|^2 - 4 ra^2 det^2, whose sign is
// that of the power (N = 2 det (vertex - a)); a polynomial in the input doubles.
// The weights w are the radii squared as the triangulation has them (r * r rounded to nearest),
// computed by the caller outside any rounding-mode scope.
template <class NT>
NT scaled_vertex_power(const Disk& a, const Disk& b, const Disk& c, const std::array<double, 3>& w) {
  const NT ux = difference<NT>(b.center.x(), a.center.x());
  const NT uy = difference<NT>(b.center.y(), a.center.y());
  const NT vx = difference<NT>(c.center.x(), a.center.x());
  const NT vy = difference<NT>(c.center.y(), a.center.y());
  // The weights as the triangulation has them, so that this classification and the
  // triangulation's grouping of faces speak of the same power diagram.
  const NT ra2 = NT(w[0]);
  const NT alpha = ux * ux + uy * uy + ra2 - NT(w[1]);
  const NT beta = vx * vx + vy * vy + ra2 - NT(w[2]);
  const NT det = ux * vy - uy * vx;
  const NT nx = alpha * vy - beta * uy;
  const NT ny = beta * ux - alpha * vx;
  return nx * nx + ny * ny - NT(4) * ra2 * det * det;
}

}  // namespace

// The exact side of the power vertex of three disks: -1 inside them, 0 on their three circles
// (a point they all pass through), +1 outside.
int power_vertex_side(const Disk& a, const Disk& b, const Disk& c) {
  // Squared here, in round-to-nearest: inside polynomial_sign's interval stage the rounding
  // mode is upward, and r * r there would be another weight.
  const std::array<double, 3> w{a.radius * a.radius, b.radius * b.radius, c.radius * c.radius};
  return exact_sign::polynomial_sign([&](auto zero) { return scaled_vertex_power<decltype(zero)>(a, b, c, w); });
}

}  // namespace cellfly::geometry
