#pragma once

// Seeded scenarios whose geometry is degenerate on purpose, with every coordinate and radius
// exactly representable (small integers times a power of two, plus an integer offset), so that
// tangencies, common points and coincidences hold exactly in the input and not only up to
// rounding: tangent chains, a disk inside another touching it, several circles through one
// point (Pythagorean triples), 3-8 circles of one pencil through two irrational points,
// duplicates, circles through another's centre, collinear
// centres, square and rhombic packings of exactly touching disks, 1 m disks next to 100 km
// disks, chains of tangent disks of mixed radii with a larger disk just covering (or just
// missing) a tangency point, start and goal on a boundary or at a tangency point, and offsets
// up to 1e6 m.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::testing {

/// One generated case: the scenario and the family it was drawn from.
struct DegenerateCase {
  std::string family;
  core::Scenario scenario;
};

namespace detail {

// Primitive Pythagorean triples a^2 + b^2 = c^2.
inline constexpr std::array<std::array<int, 3>, 16> kTriples{{{3, 4, 5},
                                                              {5, 12, 13},
                                                              {8, 15, 17},
                                                              {7, 24, 25},
                                                              {20, 21, 29},
                                                              {12, 35, 37},
                                                              {9, 40, 41},
                                                              {28, 45, 53},
                                                              {11, 60, 61},
                                                              {33, 56, 65},
                                                              {16, 63, 65},
                                                              {48, 55, 73},
                                                              {13, 84, 85},
                                                              {36, 77, 85},
                                                              {39, 80, 89},
                                                              {65, 72, 97}}};

class DegenerateBuilder {
 public:
  explicit DegenerateBuilder(std::uint64_t seed) : rng_(seed) {}

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin() { return pick(0, 1) == 1; }
  std::mt19937_64& rng() { return rng_; }

  // A vector (a, b) of length c from a triple, in one of its 8 orientations, times k.
  core::Vec2 triple_vector(int t, double k, double* length) {
    const auto& tr = kTriples[static_cast<std::size_t>(t)];
    double a = tr[0];
    double b = tr[1];
    if (coin()) std::swap(a, b);
    if (coin()) a = -a;
    if (coin()) b = -b;
    *length = tr[2] * k;
    return {a * k, b * k};
  }

  void add(std::vector<core::Station>& out, core::Vec2 centre, double radius) {
    out.push_back({"g" + std::to_string(out.size()), centre, radius});
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace detail

/// The case of index `index` of the families, reproducible from (seed, index).
inline DegenerateCase degenerate_case(std::uint64_t seed, int index) {
  detail::DegenerateBuilder b(seed * 1000003ULL + static_cast<std::uint64_t>(index));
  using core::Vec2;
  DegenerateCase out;
  std::vector<core::Station>& st = out.scenario.stations;
  // A scale that is a power of two keeps every product exact.
  const double unit = std::ldexp(1.0, b.pick(-2, 6));
  std::vector<Vec2> specials;  // candidate start/goal points: boundary and tangency points
  std::vector<Vec2> ends;      // a family's own start and goal, if it chooses them
  const int family = index % 12;
  switch (family) {
    case 0: {  // a tangent chain along a line with a triple's direction
      out.family = "tangent-chain";
      double len = 0.0;
      const Vec2 step = b.triple_vector(b.pick(0, 15), unit, &len);
      const int n = b.pick(2, 6);
      Vec2 c(0.0, 0.0);
      for (int i = 0; i < n; ++i) {
        b.add(st, c, 0.5 * len);
        if (i + 1 < n) specials.push_back(c + 0.5 * step);
        c += step;
      }
      if (b.coin()) b.add(st, Vec2(step.x(), step.y()) * 0.5 + Vec2(-step.y(), step.x()) * 0.5, 0.5 * len);
      break;
    }
    case 1: {  // a disk inside another touching it, with a third externally tangent there
      out.family = "inner-tangent";
      const double r = unit * b.pick(3, 8);
      const double s = unit * b.pick(1, static_cast<int>(r / unit) - 1);
      b.add(st, Vec2(0.0, 0.0), r);
      b.add(st, Vec2(r - s, 0.0), s);
      const double t = unit * b.pick(1, 6);
      b.add(st, Vec2(r + t, 0.0), t);
      specials.push_back(Vec2(r, 0.0));
      if (b.coin()) b.add(st, Vec2(r + 2.0 * t + unit * b.pick(1, 4), 0.0), unit * b.pick(1, 4) + t);
      break;
    }
    case 2:
    case 3: {  // 3-8 circles through one point
      out.family = "common-point";
      const int n = b.pick(3, 8);
      for (int i = 0; i < n; ++i) {
        double len = 0.0;
        const Vec2 c = b.triple_vector(b.pick(0, 15), unit * b.pick(1, 3), &len);
        b.add(st, c, len);
        specials.push_back(2.0 * c);
      }
      specials.push_back(Vec2(0.0, 0.0));
      break;
    }
    case 4: {  // duplicates and circles through another's centre
      out.family = "duplicates";
      double len = 0.0;
      const Vec2 c = b.triple_vector(b.pick(0, 15), unit, &len);
      b.add(st, Vec2(0.0, 0.0), len);
      b.add(st, Vec2(0.0, 0.0), len);
      b.add(st, c, len);  // through the first centre
      if (b.coin()) b.add(st, c, len);
      b.add(st, 2.0 * c, len);
      specials.push_back(c);
      specials.push_back(Vec2(0.0, 0.0));
      break;
    }
    case 5: {  // collinear centres, overlapping, tangent and nested along the x axis
      out.family = "collinear";
      const int n = b.pick(3, 7);
      double x = 0.0;
      for (int i = 0; i < n; ++i) {
        const double r = unit * b.pick(1, 6);
        b.add(st, Vec2(x + r, 0.0), r);
        specials.push_back(Vec2(x, 0.0));
        x += r * (b.coin() ? 2.0 : 1.0);
      }
      break;
    }
    case 6: {  // a square grid of exactly touching disks
      out.family = "square-grid";
      const double r = unit * b.pick(1, 5);
      const int nx = b.pick(2, 5);
      const int ny = b.pick(1, 4);
      for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
          if (b.pick(0, 9) == 0) continue;
          b.add(st, Vec2(2.0 * r * i, 2.0 * r * j), r);
          specials.push_back(Vec2(2.0 * r * i + r, 2.0 * r * j));
        }
      }
      if (st.empty()) b.add(st, Vec2(0.0, 0.0), r);
      break;
    }
    case 7: {  // a rhombic packing: neighbours along both basis vectors touch exactly
      out.family = "rhombic-packing";
      double len = 0.0;
      const Vec2 e2 = b.triple_vector(b.pick(0, 15), unit, &len);
      const Vec2 a1(len, 0.0);
      const int n1 = b.pick(2, 4);
      const int n2 = b.pick(2, 3);
      for (int i = 0; i < n1; ++i) {
        for (int j = 0; j < n2; ++j) {
          b.add(st, a1 * i + e2 * j, 0.5 * len);
          specials.push_back(a1 * i + e2 * j + 0.5 * a1);
          specials.push_back(a1 * i + e2 * j + 0.5 * e2);
        }
      }
      break;
    }
    case 8: {  // disks of 1 m next to disks of 100 km, touching
      out.family = "mixed-scale";
      const double big = 100000.0;
      b.add(st, Vec2(0.0, 0.0), big);
      const int n = b.pick(1, 4);
      double x = big;
      for (int i = 0; i < n; ++i) {
        const double r = b.pick(1, 2);
        b.add(st, Vec2(x + r * (b.coin() ? 1.0 : 0.5), 0.0), r);
        specials.push_back(Vec2(x, 0.0));
        x += r;
      }
      specials.push_back(Vec2(big, 0.0));
      specials.push_back(Vec2(big - 0.5, 0.0));
      break;
    }
    case 9: {  // three circles through one point, the shape (one small, two large)
      out.family = "three-through-point";
      for (int i = 0; i < 3; ++i) {
        double len = 0.0;
        const Vec2 c = b.triple_vector(b.pick(0, 15), unit * b.pick(1, 8), &len);
        b.add(st, c, len);
        specials.push_back(2.0 * c);
      }
      specials.push_back(Vec2(0.0, 0.0));
      break;
    }
    case 11: {  // 3-8 circles of one pencil: centres on a line, all through two irrational points
      out.family = "irrational-common-points";
      // The common points are m +- h on the radical axis (offset m along the line), with h^2 = H
      // odd and no square: h is irrational. Each factorisation H = f g (f < g) gives two
      // circles through both points: centres m -+ (g - f) / 2, radius (f + g) / 2.
      static constexpr std::array<int, 6> kSquaredHalfChords{15, 21, 45, 63, 105, 165};
      const int h2 = kSquaredHalfChords[static_cast<std::size_t>(b.pick(0, 5))];
      std::vector<std::array<int, 2>> pencil;  // (centre's offset from m, radius)
      for (int f = 1; f * f < h2; f += 2) {
        if (h2 % f != 0) continue;
        const int g = h2 / f;
        pencil.push_back({(g - f) / 2, (f + g) / 2});
        pencil.push_back({-(g - f) / 2, (f + g) / 2});
      }
      std::shuffle(pencil.begin(), pencil.end(), b.rng());
      pencil.resize(static_cast<std::size_t>(b.pick(3, std::min(8, static_cast<int>(pencil.size())))));
      // Along a triple's direction (a, b) of length c: lengths scale by c, and stay exact.
      double c = 0.0;
      const Vec2 along = b.triple_vector(b.pick(0, 15), unit, &c);
      const Vec2 across(-along.y(), along.x());
      const int m = b.pick(-3, 3);
      const double root = std::floor(std::sqrt(static_cast<double>(h2)));  // just inside the chord
      for (const auto& [q, r] : pencil) {
        b.add(st, along * static_cast<double>(m + q), r * c);
        specials.push_back(along * static_cast<double>(m + q + r));
        specials.push_back(along * static_cast<double>(m + q - r));
      }
      specials.push_back(along * static_cast<double>(m));
      specials.push_back(along * static_cast<double>(m) + across * root);
      specials.push_back(along * static_cast<double>(m) - across * root);
      if (b.coin()) {  // a disk off the line, so that the triangulation is two-dimensional
        const int k = b.pick(2, 6) * (b.coin() ? 1 : -1);
        b.add(st, along * static_cast<double>(m + b.pick(-2, 2)) + across * static_cast<double>(k),
              (std::abs(k) + b.pick(-1, 2)) * c);
      }
      break;
    }
    case 10: {  // a chain of tangent disks of mixed radii, a larger disk just past a tangency
      // The motif of a visibility failure at 1e6 m: two disks touch at a point (a rational,
      // usually no double) that a third, larger disk covers by less than a unit, so the passage
      // is a sliver between the corners of its circle with the two, a few centimetres apart.
      out.family = "tangent-lattice";
      // One triple's length c for the whole chain (in its 8 orientations), every radius a
      // multiple of c units: the tangency points are then lattice points (doubles), and a path
      // through one stays exactly covered.
      const int t = b.pick(0, 5);
      const double c_unit = unit * detail::kTriples[static_cast<std::size_t>(t)][2];
      const int n = b.pick(2, 4);
      Vec2 c(0.0, 0.0);
      int j = b.pick(1, 3);  // the radius in units of c_unit
      b.add(st, c, c_unit * j);
      // Whether a disk touches one of the disks but `skip` (externally or internally): a
      // touching point made by accident is usually no double, and no double point would then
      // lie in both disks, so such disks are drawn again.
      auto touches = [&](const Vec2& at_centre, double radius, std::size_t skip) {
        for (std::size_t i = 0; i < st.size(); ++i) {
          if (i == skip) continue;
          const double d2 = (st[i].position - at_centre).squaredNorm();
          const double sum = st[i].radius + radius;
          const double diff = st[i].radius - radius;
          if (d2 == sum * sum || d2 == diff * diff) return true;
        }
        return false;
      };
      std::vector<Vec2> touching;
      for (int i = 1; i < n; ++i) {
        // The next centre along the triple's direction, k c units away: radius (k - j) c units;
        // it touches its predecessor only.
        int k = 0;
        Vec2 step(0.0, 0.0);
        for (int tries = 0; tries < 16; ++tries) {
          k = j + b.pick(1, 3);
          double len = 0.0;
          step = b.triple_vector(t, unit * k, &len);
          if (!touches(c + step, c_unit * (k - j), st.size() - 1)) break;
        }
        touching.push_back(c + step * static_cast<double>(j) / static_cast<double>(k));  // exact
        c += step;
        j = k - j;
        b.add(st, c, c_unit * j);
      }
      // The cover: a lattice centre some units off a tangency point, its radius the distance
      // rounded up to a unit (the point inside by less than a unit) or down (just outside).
      const Vec2 at = touching[static_cast<std::size_t>(b.pick(0, static_cast<int>(touching.size()) - 1))];
      const Vec2 centre = at + Vec2(unit * b.pick(-12, 12), unit * b.pick(-12, 12));
      const double reach = (centre - at).norm() / unit;
      // The cover and an extra disk touch no disk.
      auto add_untouching = [&](const Vec2& at_centre, double radius) {
        for (int tries = 0; tries < 16 && touches(at_centre, radius, st.size()); ++tries) radius += unit;
        b.add(st, at_centre, radius);
      };
      add_untouching(centre, unit * std::max(1.0, b.pick(0, 3) == 0 ? std::floor(reach) : std::ceil(reach)));
      if (b.coin()) add_untouching(centre + Vec2(unit * b.pick(-8, 8), unit * b.pick(-8, 8)), unit * b.pick(1, 6));
      for (const Vec2& p : touching) specials.push_back(p);
      // From the first disk of the chain to the last, so that the path crosses the tangencies.
      ends = {st.front().position + Vec2(0.0, 0.5 * st.front().radius * (b.pick(0, 2) - 1)),
              st[static_cast<std::size_t>(n - 1)].position +
                  Vec2(0.5 * st[static_cast<std::size_t>(n - 1)].radius * (b.pick(0, 2) - 1), 0.0)};
      break;
    }
    default: {  // two tangent disks and a third through the tangency point
      out.family = "tangent-plus-through";
      double len = 0.0;
      const Vec2 c = b.triple_vector(b.pick(0, 15), unit, &len);
      b.add(st, -1.0 * c, len);
      b.add(st, c, len);
      double len2 = 0.0;
      const Vec2 c2 = b.triple_vector(b.pick(0, 15), unit, &len2);
      b.add(st, c2, len2);
      specials.push_back(Vec2(0.0, 0.0));
      specials.push_back(2.0 * c);
      specials.push_back(-2.0 * c);
      break;
    }
  }
  // Start and goal: a boundary or tangency point, a centre, or a point between.
  auto endpoint = [&]() -> Vec2 {
    const int kind = b.pick(0, 2);
    if (kind == 0 && !specials.empty())
      return specials[static_cast<std::size_t>(b.pick(0, static_cast<int>(specials.size()) - 1))];
    const core::Station& s = st[static_cast<std::size_t>(b.pick(0, static_cast<int>(st.size()) - 1))];
    if (kind == 1) return s.position;
    return s.position + Vec2(0.5 * s.radius * (b.pick(0, 2) - 1), 0.25 * s.radius * (b.pick(0, 2) - 1));
  };
  Vec2 start = ends.empty() ? endpoint() : ends[0];
  Vec2 goal = ends.empty() ? endpoint() : ends[1];
  for (int tries = 0; tries < 4 && start == goal; ++tries) goal = endpoint();
  // Offsets by integers up to 1e6 m keep everything exact (all values are multiples of 2^-2
  // below 2^21, far inside the 53 bits). The tangent lattice is mostly at 1e6 m.
  const int shift = family == 10 && b.coin() ? 3 : b.pick(0, 3);
  const Vec2 offset = shift == 0 ? Vec2(0.0, 0.0)
                                 : Vec2(b.pick(-1000, 1000) * (shift == 3 ? 1000.0 : 1.0),
                                        b.pick(-1000, 1000) * (shift == 3 ? 1000.0 : 1.0));
  for (core::Station& s : st) s.position += offset;
  out.scenario.start = start + offset;
  out.scenario.goal = goal + offset;
  out.scenario.name = out.family + "-" + std::to_string(index);
  return out;
}

}  // namespace cellfly::testing
