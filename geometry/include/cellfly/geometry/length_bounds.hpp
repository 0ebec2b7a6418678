#pragma once

#include <array>
#include <span>

#include "cellfly/geometry/vec2.hpp"

namespace cellfly::geometry {

/// Rigorous bounds [lo, hi] on the exact length sum |w_{i+1} - w_i| of a polyline whose
/// vertices are the given doubles (taken as exact rationals): interval arithmetic with directed
/// rounding, so lo <= exact length <= hi.
std::array<double, 2> polyline_length_bounds(std::span<const Vec2> points);

}  // namespace cellfly::geometry
