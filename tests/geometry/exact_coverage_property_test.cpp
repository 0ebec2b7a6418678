// exact_segment_coverage against a brute force in 2000-bit floating point: random segments and
// disks, many built to graze a circle, touch a tangency or end on a circle, by 0 or 1 ulp.
// Coordinates are multiples of 2^-3 up to 2^10 (and such values moved by an ulp), so every
// coefficient of the quadratics is exact in 2000 bits, and two chord ends that differ at all
// differ by far more than 2^-1000 (a nonzero algebraic number of degree <= 4 whose integer
// conjugates are below 2^160 is above 2^-480 in absolute value): the brute force joins chords
// closer than 2^-1000 and is then the exact decision.

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "cellfly/geometry/exact_coverage.hpp"
#include "support/seeded_property.hpp"

namespace cellfly::geometry {
namespace {

using Big =
    boost::multiprecision::number<boost::multiprecision::cpp_bin_float<2000, boost::multiprecision::digit_base_2>,
                                  boost::multiprecision::et_off>;

struct BruteForce {
  bool covered = false;
  std::vector<std::pair<double, double>> pieces;
};

BruteForce brute_force(const Vec2& p, const Vec2& q, const std::vector<Disk>& disks) {
  const Big tie = boost::multiprecision::ldexp(Big(1), -1000);
  const Big px(p.x()), py(p.y());
  const Big dx = Big(q.x()) - px, dy = Big(q.y()) - py;
  const Big a = dx * dx + dy * dy;
  BruteForce out;
  if (a == 0) {
    for (const Disk& d : disks) {
      const Big ex = px - Big(d.center.x()), ey = py - Big(d.center.y()), r(d.radius);
      if (ex * ex + ey * ey <= r * r) out.covered = true;
    }
    if (!out.covered) out.pieces.emplace_back(0.0, 1.0);
    return out;
  }
  std::vector<std::pair<Big, Big>> chords;
  for (const Disk& d : disks) {
    const Big mx = px - Big(d.center.x()), my = py - Big(d.center.y()), r(d.radius);
    const Big b = mx * dx + my * dy;
    const Big k = mx * mx + my * my - r * r;
    const Big disc = b * b - a * k;
    if (disc < 0) continue;
    const Big root = sqrt(disc);
    Big lo = (-b - root) / a, hi = (-b + root) / a;
    if (lo > 1 + tie || hi < -tie) continue;
    chords.emplace_back(std::max(lo, Big(0)), std::min(hi, Big(1)));
  }
  std::sort(chords.begin(), chords.end());
  Big reach = -1;
  bool started = false;
  for (const auto& [lo, hi] : chords) {
    if (!started) {
      if (lo > tie) out.pieces.emplace_back(0.0, static_cast<double>(lo));
      reach = hi;
      started = true;
      continue;
    }
    if (lo > reach + tie) out.pieces.emplace_back(static_cast<double>(reach), static_cast<double>(lo));
    reach = std::max(reach, hi);
  }
  if (!started) {
    out.pieces.emplace_back(0.0, 1.0);
  } else if (reach < 1 - tie) {
    out.pieces.emplace_back(static_cast<double>(reach), 1.0);
  }
  out.covered = out.pieces.empty();
  return out;
}

// A multiple of 1/8 in [-range, range].
double grid(std::mt19937_64& rng, int range) {
  return static_cast<double>(std::uniform_int_distribution<int>(-8 * range, 8 * range)(rng)) / 8.0;
}
double radius(std::mt19937_64& rng) {
  return static_cast<double>(std::uniform_int_distribution<int>(4, 8 * 200)(rng)) / 8.0;
}
// x, or x moved by one ulp either way.
double jiggle(std::mt19937_64& rng, double x) {
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0: return std::nextafter(x, -1e300);
    case 1: return std::nextafter(x, 1e300);
    default: return x;
  }
}

struct Case {
  Vec2 p;
  Vec2 q;
  std::vector<Disk> disks;
};

Case make_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Case c;
  const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
  const int n = std::uniform_int_distribution<int>(1, 6)(rng);
  for (int i = 0; i < n; ++i) c.disks.push_back({{grid(rng, 400), grid(rng, 400)}, radius(rng)});
  c.p = {grid(rng, 600), grid(rng, 600)};
  c.q = {grid(rng, 600), grid(rng, 600)};
  const Disk d = c.disks.front();
  switch (kind) {
    case 0:  // random
      break;
    case 1: {  // horizontal or vertical tangent to disk 0, moved by an ulp
      const double side = std::uniform_int_distribution<int>(0, 1)(rng) ? 1.0 : -1.0;
      const double y = jiggle(rng, d.center.y() + side * d.radius);
      c.p = {d.center.x() - radius(rng), y};
      c.q = {d.center.x() + radius(rng), y};
      if (std::uniform_int_distribution<int>(0, 1)(rng)) {  // the same mirrored in x = y: a vertical tangent
        c.p = {c.p.y(), c.p.x()};
        c.q = {c.q.y(), c.q.x()};
        c.disks.front().center = {d.center.y(), d.center.x()};
      }
      break;
    }
    case 2: {  // a chain of externally tangent disks along x (radii maybe an ulp off), the centre line
      double x = d.center.x();
      c.disks.clear();
      const int m = std::uniform_int_distribution<int>(2, 4)(rng);
      double r = d.radius;
      for (int i = 0; i < m; ++i) {
        c.disks.push_back({{x, d.center.y()}, jiggle(rng, r)});
        const double next = radius(rng);
        x += r + next;
        r = next;
      }
      const double y = jiggle(rng, d.center.y());
      c.p = {jiggle(rng, d.center.x()), y};
      c.q = {jiggle(rng, c.disks.back().center.x()), jiggle(rng, y)};
      break;
    }
    case 3: {                                 // an end point on the circle of disk 0 (a 3-4-5 point), moved by an ulp
      const double s = d.radius / 5.0 * 8.0;  // radius 5 s / 8 with s a whole number of eighths
      const double r = 5.0 * std::floor(s) / 8.0;
      if (r <= 0.0) break;
      c.disks.front().radius = r;
      const double u = 3.0 * std::floor(s) / 8.0;
      const double v = 4.0 * std::floor(s) / 8.0;
      c.q = {jiggle(rng, d.center.x() + u), jiggle(rng, d.center.y() + v)};
      c.p = d.center;
      break;
    }
    default: {  // the segment between two crossing points' neighbourhood: both ends inside two disks
      c.p = {jiggle(rng, d.center.x()), jiggle(rng, d.center.y())};
      const Disk& e = c.disks.back();
      c.q = {jiggle(rng, e.center.x()), jiggle(rng, e.center.y())};
      break;
    }
  }
  return c;
}

TEST(ExactCoverageProperty, AgreesWithBruteForce) {
  cellfly::testing::check_seeded(
      [](std::uint64_t seed) {
        const Case c = make_case(seed);
        const SegmentCoverage exact = exact_segment_coverage(c.p, c.q, c.disks);
        const BruteForce reference = brute_force(c.p, c.q, c.disks);
        RC_ASSERT(exact.covered == reference.covered);
        RC_ASSERT(exact.uncovered.size() == reference.pieces.size());
        for (std::size_t i = 0; i < reference.pieces.size(); ++i) {
          RC_ASSERT(std::abs(exact.uncovered[i].lo - reference.pieces[i].first) <= 1e-9);
          RC_ASSERT(std::abs(exact.uncovered[i].hi - reference.pieces[i].second) <= 1e-9);
        }
      },
      20211017, 3000);
}

// The kinds of case above that graze, end on a circle or chain tangencies must reach both
// verdicts, or the property would not be testing the boundary.
TEST(ExactCoverageProperty, BoundaryCasesReachBothVerdicts) {
  int covered = 0;
  int uncovered = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    std::mt19937_64 rng(seed);
    if (std::uniform_int_distribution<int>(0, 4)(rng) != 2) continue;  // the tangent chains
    const Case c = make_case(seed);
    (exact_segment_coverage(c.p, c.q, c.disks).covered ? covered : uncovered) += 1;
  }
  EXPECT_GT(covered, 20);
  EXPECT_GT(uncovered, 20);
}

}  // namespace
}  // namespace cellfly::geometry
