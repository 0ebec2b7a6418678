// power_vertex_side decides on the weights the triangulation has, the radii squared in double
// (rounded to nearest). Checked against the power of the power vertex computed in exact
// rationals (boost::multiprecision::cpp_rational, Cramer's rule), on circles through one lattice
// point whose radii are square roots of integers w: there r * r rounds to w but exceeds it, so
// the vertex lies exactly on the circles of those weights, and a square taken under upward
// rounding (the interval stage's mode) would be the next double, another weight.
#include "decomposition/power_vertex_side.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <random>
#include <vector>

namespace cellfly::geometry {
namespace {

using Q = boost::multiprecision::cpp_rational;

Q rational(double x) { return Q(x); }  // exact: every double is a rational

// The sign of |X - a|^2 - wa, X the power vertex of the weighted points (centre, fl(r * r)),
// solved exactly from 2 (b - a).X = |b|^2 - |a|^2 - wb + wa and the same for c.
int exact_side(const Disk& a, const Disk& b, const Disk& c) {
  const Q ax = rational(a.center.x()), ay = rational(a.center.y());
  const Q bx = rational(b.center.x()), by = rational(b.center.y());
  const Q cx = rational(c.center.x()), cy = rational(c.center.y());
  const Q wa = rational(a.radius * a.radius);
  const Q wb = rational(b.radius * b.radius);
  const Q wc = rational(c.radius * c.radius);
  const Q m11 = 2 * (bx - ax), m12 = 2 * (by - ay);
  const Q m21 = 2 * (cx - ax), m22 = 2 * (cy - ay);
  const Q r1 = bx * bx + by * by - ax * ax - ay * ay - wb + wa;
  const Q r2 = cx * cx + cy * cy - ax * ax - ay * ay - wc + wa;
  const Q det = m11 * m22 - m12 * m21;
  const Q x = (r1 * m22 - m12 * r2) / det;
  const Q y = (m11 * r2 - r1 * m21) / det;
  const Q power = (x - ax) * (x - ax) + (y - ay) * (y - ay) - wa;
  return power > 0 ? 1 : power < 0 ? -1 : 0;
}

// Integers w below 150 that are sums of two squares, with r = sqrt(w) in double such that
// r * r rounds to w and exceeds it (checked below), and their lattice points on x^2 + y^2 = w.
constexpr std::array<int, 5> kInexactSquares{17, 34, 90, 137, 145};

std::vector<Vec2> lattice_circle(int w) {
  std::vector<Vec2> out;
  for (int x = -12; x <= 12; ++x) {
    for (int y = -12; y <= 12; ++y) {
      if (x * x + y * y == w) out.emplace_back(x, y);
    }
  }
  return out;
}

TEST(PowerVertexSide, TheRadiiSquaresAreInexactButRoundToTheIntegers) {
  for (const int w : kInexactSquares) {
    const double r = std::sqrt(static_cast<double>(w));
    EXPECT_EQ(r * r, static_cast<double>(w)) << w;
    EXPECT_GT(rational(r) * rational(r), Q(w)) << w;
    EXPECT_GE(lattice_circle(w).size(), 8u) << w;
  }
}

// Hand-computed: (4,1), (-4,1), (-1,-4) lie on x^2 + y^2 = 17, so the circles of squared
// radius 17 around them pass through the origin, their power vertex; so do those around (5,-3)
// and (-3,-5) (34) and (12,-1) (145), and, about P = (1e6, -1e6), those around P + (-5,3) (34),
// P + (-12,1) (145) and P + (-1,4) (17) pass through P. All on the circles. (The last two
// triples were decided -1, inside, when the interval stage squared the radii itself.)
TEST(PowerVertexSide, OnTheCirclesThroughOnePointWithInexactSquares) {
  const double r17 = std::sqrt(17.0);
  const double r34 = std::sqrt(34.0);
  const double r145 = std::sqrt(145.0);
  const Vec2 p(1e6, -1e6);
  const std::array<std::array<Disk, 3>, 3> triples{{
      {Disk{{4.0, 1.0}, r17}, Disk{{-4.0, 1.0}, r17}, Disk{{-1.0, -4.0}, r17}},
      {Disk{{5.0, -3.0}, r34}, Disk{{-3.0, -5.0}, r34}, Disk{{12.0, -1.0}, r145}},
      {Disk{p + Vec2(-5.0, 3.0), r34}, Disk{p + Vec2(-12.0, 1.0), r145}, Disk{p + Vec2(-1.0, 4.0), r17}},
  }};
  for (const auto& [a, b, c] : triples) {
    EXPECT_EQ(exact_side(a, b, c), 0);
    EXPECT_EQ(power_vertex_side(a, b, c), 0);
    EXPECT_EQ(power_vertex_side(b, c, a), 0);
    EXPECT_EQ(power_vertex_side(c, a, b), 0);
  }
}

// Circles through one lattice point P (at the origin, or a million metres away), with centres
// at lattice points of x^2 + y^2 = w around it for one or several w: on the circles. Then one
// radius one ulp larger or smaller, where the answer is whatever the exact sign is.
TEST(PowerVertexSide, AgreesWithExactRationalsOnCommonPoints) {
  std::mt19937_64 rng(20261220);
  int on = 0;
  int off = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double shift = trial % 3 == 0 ? 0.0 : trial % 3 == 1 ? 1000.0 : 1e6;
    const Vec2 p(shift, -shift);
    std::array<Disk, 3> d;
    std::array<int, 3> w{};
    for (Disk& disk : d) {
      const int k = std::uniform_int_distribution<int>(0, static_cast<int>(kInexactSquares.size()) - 1)(rng);
      const std::vector<Vec2> pts = lattice_circle(kInexactSquares[static_cast<std::size_t>(k)]);
      const Vec2 q = pts[std::uniform_int_distribution<std::size_t>(0, pts.size() - 1)(rng)];
      w[static_cast<std::size_t>(&disk - d.data())] = kInexactSquares[static_cast<std::size_t>(k)];
      disk = Disk{p + q, std::sqrt(static_cast<double>(kInexactSquares[static_cast<std::size_t>(k)]))};
    }
    const Vec2 u = d[1].center - d[0].center;
    const Vec2 v = d[2].center - d[0].center;
    if (cross(u, v) == 0.0) continue;  // collinear centres: no power vertex
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " w " << w[0] << " " << w[1] << " " << w[2]
                                      << " centres - P " << (d[0].center - p).transpose() << ", "
                                      << (d[1].center - p).transpose() << ", " << (d[2].center - p).transpose());
    const int exact = exact_side(d[0], d[1], d[2]);
    EXPECT_EQ(exact, 0);
    EXPECT_EQ(power_vertex_side(d[0], d[1], d[2]), exact);
    ++on;
    d[2].radius = std::nextafter(d[2].radius, trial % 2 == 0 ? 0.0 : 1e9);
    const int moved = exact_side(d[0], d[1], d[2]);
    EXPECT_EQ(power_vertex_side(d[0], d[1], d[2]), moved);
    off += moved != 0 ? 1 : 0;
  }
  EXPECT_GT(on, 2000);
  EXPECT_GT(off, 1000);
}

}  // namespace
}  // namespace cellfly::geometry
