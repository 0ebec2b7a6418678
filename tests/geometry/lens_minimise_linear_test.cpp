#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cellfly/geometry/lens.hpp"

namespace cellfly::geometry {
namespace {

// Brute force: the minimum of c . u over the lens is attained on its boundary, which is made
// of the arc of each circle inside the other disk (plus the corners). Sample both circles
// finely and keep the samples that lie in both disks (to 1e-12 relative: a sample of one of
// two coincident circles must count as inside the other).
double brute_force_min(const Lens& lens, const Vec2& c, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (const Disk* d : {&lens.a, &lens.b}) {
    for (int i = 0; i < samples; ++i) {
      const double t = 2.0 * std::numbers::pi * i / samples;
      const Vec2 u = d->center + d->radius * Vec2(std::cos(t), std::sin(t));
      auto inside = [&](const Disk& e) { return (u - e.center).norm() <= e.radius * (1.0 + 1e-12); };
      if (inside(lens.a) && inside(lens.b)) best = std::min(best, c.dot(u));
    }
  }
  const CircleIntersection corners = lens.corners();
  for (int k = 0; k < corners.count; ++k) best = std::min(best, c.dot(corners.points[k]));
  return best;
}

struct LensCase {
  const char* name;
  Lens lens;
};

std::vector<LensCase> lens_cases() {
  return {
      {"crossing", {{{0.0, 0.0}, 1.0}, {{1.2, 0.3}, 0.8}}},
      {"thin-crossing", {{{0.0, 0.0}, 1.0}, {{1.99, 0.0}, 1.0}}},
      {"deep-crossing", {{{0.0, 0.0}, 1.0}, {{0.2, 0.1}, 1.1}}},
      {"b-inside-a", {{{0.0, 0.0}, 2.0}, {{0.5, 0.2}, 0.7}}},
      {"a-inside-b", {{{0.3, -0.4}, 0.5}, {{0.0, 0.0}, 3.0}}},
      {"internally-tangent", {{{0.0, 0.0}, 2.0}, {{1.0, 0.0}, 1.0}}},
      {"externally-tangent", {{{0.0, 0.0}, 1.0}, {{2.0, 0.0}, 1.0}}},
      {"coincident", {{{0.5, 0.5}, 1.0}, {{0.5, 0.5}, 1.0}}},
      {"kilometre-scale", {{{1000.0, 2000.0}, 500.0}, {{1700.0, 2100.0}, 500.0}}},
  };
}

TEST(LensMinimiseLinear, MatchesBruteForceSampling) {
  const int samples = 10000;
  for (const LensCase& lc : lens_cases()) {
    const double scale = std::max(lc.lens.a.radius, lc.lens.b.radius);
    for (int k = 0; k < 48; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 48.0 + 0.01;
      const double magnitude = 0.3 + 1.7 * (k % 5) / 4.0;
      const Vec2 c = magnitude * Vec2(std::cos(angle), std::sin(angle));
      const Vec2 w = lc.lens.minimise_linear(c);
      const double brute = brute_force_min(lc.lens, c, samples);
      EXPECT_TRUE(lc.lens.contains(w)) << lc.name << " k=" << k;
      // No sample of the lens does better than the closed form...
      EXPECT_LE(c.dot(w), brute + 1e-12 * scale) << lc.name << " k=" << k;
      // ...and the closed form is no lower than the true minimum, which lies below the sampled
      // one by at most |c| R (2 pi / samples)^2 / 2. The predicates accept points up to
      // slack(R) outside a disk; near a tangency that moves the answer by up to sqrt(2 R slack).
      const double sampling = c.norm() * scale * 0.5 * std::pow(2.0 * std::numbers::pi / samples, 2);
      const double tolerance = c.norm() * 2.0 * std::sqrt(2.0 * scale * slack(scale));
      EXPECT_GE(c.dot(w), brute - sampling - tolerance) << lc.name << " k=" << k;
      if (std::string(lc.name) != "externally-tangent" && std::string(lc.name) != "internally-tangent") {
        EXPECT_GE(c.dot(w), brute - sampling - 1e-10 * scale * c.norm()) << lc.name << " k=" << k;
      }
    }
  }
}

// Directions pointing into a corner's normal cone give the corner itself (hand-computed:
// unit disks at (0,0) and (1.6,0) cross at (0.8, +-0.6)).
TEST(LensMinimiseLinear, CornerForDirectionsBetweenTheNormals) {
  const Lens lens{{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}};
  const Vec2 w = lens.minimise_linear(Vec2(0.0, 1.0));  // minimise y: the lower corner
  EXPECT_NEAR(w.x(), 0.8, 1e-12);
  EXPECT_NEAR(w.y(), -0.6, 1e-12);
  // Minimising -x: the leftmost point of disk b, (0.6, 0), lies in disk a.
  const Vec2 v = lens.minimise_linear(Vec2(1.0, 0.0));
  EXPECT_NEAR(v.x(), 0.6, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace cellfly::geometry
