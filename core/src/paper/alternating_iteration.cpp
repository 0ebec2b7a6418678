#include "cellfly/core/paper/alternating_iteration.hpp"

#include <algorithm>
#include <stdexcept>

#include "cellfly/core/path_result.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::paper {

namespace {

using geometry::Lens;

enum class Boundary { A, B };

double local_cost(const Vec2& p, const Vec2& u, const Vec2& q) { return (u - p).norm() + (q - u).norm(); }

// A minimiser of |u - p| + |u - q| over the lens, given p in disk a and q in disk b.
Vec2 best_handover(const Lens& lens, const Vec2& p, const Vec2& q, Boundary boundary, const Vec2& current) {
  if (const auto chord = lens.clip(p, q)) {
    const double s = boundary == Boundary::A ? chord->hi : chord->lo;
    return p + s * (q - p);
  }
  // The chord misses the lens: with p in D_a and q in D_b the minimiser is a corner
  // (a separating tangent at an arc point would have p or q on the wrong side).
  const geometry::CircleIntersection corners = lens.corners();
  if (corners.count == 1) return corners.points[0];
  if (corners.count == 2) {
    return local_cost(p, corners.points[0], q) <= local_cost(p, corners.points[1], q) ? corners.points[0]
                                                                                       : corners.points[1];
  }
  return current;  // nested or coincident disks always meet the chord; keep the point
}

}  // namespace

AlternatingResult alternate_handovers(const SequenceProblem& problem, const AlternatingOptions& options,
                                      const std::vector<Vec2>* initial) {
  const std::size_t n_disks = problem.disks.size();
  if (n_disks == 0) throw std::invalid_argument("alternate_handovers: empty sequence");
  const std::size_t n_lens = n_disks - 1;

  std::vector<Lens> lenses;
  lenses.reserve(n_lens);
  for (std::size_t n = 0; n < n_lens; ++n) lenses.push_back({problem.disks[n], problem.disks[n + 1]});

  AlternatingResult out;
  out.points.resize(n_disks + 1);
  out.points.front() = problem.start;
  out.points.back() = problem.goal;
  if (initial != nullptr && initial->size() == n_lens) {
    std::copy(initial->begin(), initial->end(), out.points.begin() + 1);
  } else {
    const Vec2 heading = problem.goal - problem.start;
    for (std::size_t n = 0; n < n_lens; ++n) out.points[n + 1] = lenses[n].centre_line_ends(heading).on_a;
  }

  std::vector<Vec2>& u = out.points;
  double cycle_start_length = polyline_length(u);
  out.length = cycle_start_length;
  out.converged = true;
  if (n_lens > 0) {
    out.converged = false;
    while (out.iterations < options.max_iterations) {
      const Boundary boundary = out.iterations % 2 == 0 ? Boundary::B : Boundary::A;
      for (std::size_t n = 1; n <= n_lens; ++n) {
        const Vec2 candidate = best_handover(lenses[n - 1], u[n - 1], u[n + 1], boundary, u[n]);
        if (local_cost(u[n - 1], candidate, u[n + 1]) <= local_cost(u[n - 1], u[n], u[n + 1])) u[n] = candidate;
      }
      ++out.iterations;
      out.length = polyline_length(u);
      if (out.iterations % 2 == 0) {
        // Compare over a whole a+b cycle: one sweep can stall while the other still improves.
        if (cycle_start_length - out.length <= options.tolerance * out.length) {
          out.converged = true;
          break;
        }
        cycle_start_length = out.length;
      }
    }
  }
  out.kinds = classify_handovers(u);
  return out;
}

}  // namespace cellfly::core::paper
