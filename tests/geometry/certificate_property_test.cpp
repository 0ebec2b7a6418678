#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cellfly/geometry/certificates.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::geometry {
namespace {

// A crossing pair of disks, well away from tangency (radii in [0.5, 1.5]).
struct CrossingPair {
  Disk a;
  Disk b;
};

rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1 << 20),
                      [lo, hi](int k) { return lo + (hi - lo) * (static_cast<double>(k) / (1 << 20)); });
}

CrossingPair gen_pair() {
  const double ra = *in_range(0.5, 1.5);
  const double rb = *in_range(0.5, 1.5);
  const double d = *in_range(std::abs(ra - rb) + 0.2, ra + rb - 0.2);
  const double angle = *in_range(0.0, 2.0 * std::numbers::pi);
  const Vec2 ca(*in_range(-3.0, 3.0), *in_range(-3.0, 3.0));
  return {{ca, ra}, {ca + d * Vec2(std::cos(angle), std::sin(angle)), rb}};
}

Vec2 gen_in_disk(const Disk& d) {
  const double r = d.radius * std::sqrt(*in_range(0.0, 1.0));
  const double t = *in_range(0.0, 2.0 * std::numbers::pi);
  return d.center + r * Vec2(std::cos(t), std::sin(t));
}

// Distance to the lens by brute force: the nearest of the two corners (double precision) and
// 20000 samples per boundary arc.
double brute_lens_distance(const Vec2& p, const Disk& a, const Disk& b) {
  if (a.contains_strict(p) && b.contains_strict(p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const CircleIntersection corners = intersect_circles(a, b);
  for (int k = 0; k < corners.count; ++k) best = std::min(best, (corners.points[k] - p).norm());
  const int samples = 20000;
  for (const auto& [on, other] : {std::pair{a, b}, std::pair{b, a}}) {
    for (int k = 0; k < samples; ++k) {
      const double t = 2.0 * std::numbers::pi * k / samples;
      const Vec2 q = on.center + on.radius * Vec2(std::cos(t), std::sin(t));
      if ((q - other.center).norm() <= other.radius) best = std::min(best, (q - p).norm());
    }
  }
  return best;
}

RC_GTEST_PROP(CertificateProperties, LensDistanceMatchesBruteForce, ()) {
  const CrossingPair pair = gen_pair();
  const Vec2 p(*in_range(-5.0, 5.0), *in_range(-5.0, 5.0));
  const LensCheck c = certify_in_lens(p, pair.a, pair.b);
  const double brute = brute_lens_distance(p, pair.a, pair.b);
  // The samples are lens points (up to rounding), so brute >= exact; they are 2 pi R / 20000
  // apart on the arcs, so brute exceeds exact by at most half of that.
  RC_ASSERT(c.distance <= brute + 1e-12);
  RC_ASSERT(brute - c.distance <= 1.5 * std::numbers::pi / 20000 + 1e-12);
}

// The block minimiser of |u - p| + |u - q| over the lens, for p in D_a and q in D_b: a point of
// the chord pq in the lens if there is one, else the better corner (docs/math.md section 3 "Alternating
// iteration"). It must satisfy Proposition 1 and the KKT condition.
RC_GTEST_PROP(CertificateProperties, BlockMinimiserSatisfiesProposition1AndKkt, ()) {
  const CrossingPair pair = gen_pair();
  const Lens lens{pair.a, pair.b};
  // Half the cases need a chord that misses the lens (a turning minimiser).
  const bool want_turning = *rc::gen::arbitrary<bool>();
  Vec2 p;
  Vec2 q;
  std::optional<Interval> chord;
  const Vec2 axis = pair.b.center - pair.a.center;
  const double base = std::atan2(axis.y(), axis.x());
  const auto near_rim = [&](const Disk& d, double lo, double hi) {
    const double t = base + *in_range(lo, hi);
    return Vec2(d.center + d.radius * *in_range(0.8, 1.0) * Vec2(std::cos(t), std::sin(t)));
  };
  for (int attempt = 0; attempt < 100; ++attempt) {
    // For a turning case, both ends near the rims on the same side of the centre line.
    p = want_turning ? near_rim(pair.a, 0.5, 1.8) : gen_in_disk(pair.a);
    q = want_turning ? near_rim(pair.b, 1.3, 2.6) : gen_in_disk(pair.b);
    chord = lens.clip(p, q);
    if (chord.has_value() != want_turning) break;
  }
  RC_PRE(chord.has_value() != want_turning);
  Vec2 u;
  if (chord) {
    u = p + 0.5 * (chord->lo + chord->hi) * (q - p);
  } else {
    const CircleIntersection corners = lens.corners();
    RC_ASSERT(corners.count == 2);
    const auto cost = [&](const Vec2& x) { return (x - p).norm() + (q - x).norm(); };
    u = cost(corners.points[0]) <= cost(corners.points[1]) ? corners.points[0] : corners.points[1];
  }
  RC_TAG(chord ? "non-turning" : "turning");
  const Proposition1Check prop = certify_proposition1(p, u, q, pair.a, pair.b);
  RC_ASSERT(prop.pass);
  RC_ASSERT(prop.kind == (chord ? HandoverPointKind::NonTurning : HandoverPointKind::Turning) || prop.pinned ||
            (prop.segment_distance <= prop.tolerance));
  const KktCheck kkt = certify_kkt(p, u, q, pair.a, pair.b);
  RC_ASSERT(kkt.pass);
  RC_ASSERT(certify_in_lens(u, pair.a, pair.b).pass);

  // Moved 1e-4 off a corner it is no longer a turning point.
  if (!chord && prop.segment_distance > 1e-3) {
    const double t = *in_range(0.0, 2.0 * std::numbers::pi);
    const Vec2 moved = u + 1e-4 * Vec2(std::cos(t), std::sin(t));
    RC_ASSERT(certify_proposition1(p, moved, q, pair.a, pair.b).kind == HandoverPointKind::Neither);
  }
}

}  // namespace
}  // namespace cellfly::geometry
