// Directed-rounding bounds on a polyline's length (length_bounds.hpp), with CGAL's intervals.

#include "cellfly/geometry/length_bounds.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

namespace cellfly::geometry {

std::array<double, 2> polyline_length_bounds(std::span<const Vec2> points) {
  using Interval = CGAL::Interval_nt_advanced;  // correct only while the rounding mode is upward
  CGAL::Protect_FPU_rounding<true> upward;
  Interval sum(0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Interval dx = Interval(points[i].x()) - Interval(points[i - 1].x());
    const Interval dy = Interval(points[i].y()) - Interval(points[i - 1].y());
    sum += CGAL::sqrt(CGAL::square(dx) + CGAL::square(dy));
  }
  return {sum.inf(), sum.sup()};
}

}  // namespace cellfly::geometry
