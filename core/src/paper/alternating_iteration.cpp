#include "cellfly/core/paper/alternating_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "cellfly/core/path_result.hpp"
#include "cellfly/geometry/prepared_lens.hpp"
#include "cellfly/geometry/segment_disk.hpp"

namespace cellfly::core::paper {

namespace {

using geometry::PreparedLens;

enum class Boundary { A, B };

double local_cost(const Vec2& p, const Vec2& u, const Vec2& q) { return (u - p).norm() + (q - u).norm(); }

struct Chord {
  double entry_b;  // where p -> q enters disk b
  double exit_a;   // where p -> q leaves disk a
};

// The part of the chord p -> q inside the lens, for p in disk a and q in disk b (up to
// rounding): [entry into b, exit from a], empty when entry > exit. Specialised from
// Lens::clip: one root per disk, because which root matters is known.
std::optional<Chord> chord_in_lens(const PreparedLens& prepared, const Vec2& p, const Vec2& q) {
  const Vec2 f = q - p;
  const double a2 = f.squaredNorm();
  if (a2 <= 1e-300) return Chord{0.0, 0.0};
  const geometry::Disk& da = prepared.lens.a;
  const geometry::Disk& db = prepared.lens.b;
  const geometry::LineCrossing in_a = geometry::line_crossing(p - da.center, f, a2, da.radius);
  const geometry::LineCrossing in_b = geometry::line_crossing(p - db.center, f, a2, db.radius);
  if (!in_a.meets || !in_b.meets) return std::nullopt;
  const double exit_a = std::min(1.0, in_a.hi);
  const double entry_b = std::max(0.0, in_b.lo);
  if (entry_b > exit_a) return std::nullopt;
  return Chord{entry_b, exit_a};
}

// Moves u to a minimiser of |u - p| + |u - q| over the lens, given p in disk a and q in
// disk b; keeps u when the move would lengthen the path (rounding).
bool update_handover(const PreparedLens& prepared, const Vec2& p, const Vec2& q, Boundary boundary, double current,
                     Vec2& u) {
  if (const auto chord = chord_in_lens(prepared, p, q)) {
    // Any chord point costs |q - p|; the sweep's boundary picks which one.
    if ((q - p).norm() > current) return false;
    const double s = boundary == Boundary::A ? chord->exit_a : chord->entry_b;
    u = p + s * (q - p);
    return true;
  }
  // The chord misses the lens: with p in D_a and q in D_b the minimiser is a corner
  // (a separating tangent at an arc point would have p or q on the wrong side).
  const geometry::CircleIntersection& corners = prepared.corners;
  if (corners.count == 0) return false;  // nested or coincident disks always meet the chord
  std::size_t best = 0;
  double best_cost = local_cost(p, corners.points[0], q);
  if (corners.count == 2) {
    const double other = local_cost(p, corners.points[1], q);
    if (other < best_cost) {
      best = 1;
      best_cost = other;
    }
  }
  if (best_cost > current) return false;
  u = corners.points[best];
  return true;
}

}  // namespace

AlternatingResult alternate_handovers(const SequenceProblem& problem, const AlternatingOptions& options,
                                      const std::vector<Vec2>* initial) {
  const std::size_t n_disks = problem.disks.size();
  if (n_disks == 0) throw std::invalid_argument("alternate_handovers: empty sequence");
  const std::size_t n_lens = n_disks - 1;

  std::vector<PreparedLens> lenses;
  lenses.reserve(n_lens);
  for (std::size_t n = 0; n < n_lens; ++n) lenses.emplace_back(problem.disks[n], problem.disks[n + 1]);

  AlternatingResult out;
  out.points.resize(n_disks + 1);
  out.points.front() = problem.start;
  out.points.back() = problem.goal;
  if (initial != nullptr && initial->size() == n_lens) {
    std::copy(initial->begin(), initial->end(), out.points.begin() + 1);
  } else {
    const Vec2 heading = problem.goal - problem.start;
    for (std::size_t n = 0; n < n_lens; ++n) out.points[n + 1] = lenses[n].lens.centre_line_ends(heading).on_a;
  }

  std::vector<Vec2>& u = out.points;
  // leg[n] = |u_n - u_{n-1}|, kept current so that each update costs no extra square roots.
  std::vector<double> leg(n_disks + 1, 0.0);
  for (std::size_t n = 1; n <= n_disks; ++n) leg[n] = (u[n] - u[n - 1]).norm();
  auto total = [&] {
    double sum = 0.0;
    for (std::size_t n = 1; n <= n_disks; ++n) sum += leg[n];
    return sum;
  };
  double cycle_start_length = total();
  out.length = cycle_start_length;
  out.converged = true;
  if (n_lens > 0) {
    out.converged = false;
    while (out.iterations < options.max_iterations) {
      const Boundary boundary = out.iterations % 2 == 0 ? Boundary::B : Boundary::A;
      for (std::size_t n = 1; n <= n_lens; ++n) {
        if (update_handover(lenses[n - 1], u[n - 1], u[n + 1], boundary, leg[n] + leg[n + 1], u[n])) {
          leg[n] = (u[n] - u[n - 1]).norm();
          leg[n + 1] = (u[n + 1] - u[n]).norm();
        }
      }
      ++out.iterations;
      if (out.iterations % 2 == 0) {
        out.length = total();
        // Compare over a whole a+b cycle: one sweep can stall while the other still improves.
        if (cycle_start_length - out.length <= options.tolerance * out.length) {
          out.converged = true;
          break;
        }
        cycle_start_length = out.length;
      }
    }
  }
  out.length = polyline_length(u);
  out.kinds = classify_handovers(u);
  return out;
}

}  // namespace cellfly::core::paper
