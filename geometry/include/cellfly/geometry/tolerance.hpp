#pragma once

namespace cellfly::geometry {

/// Relative tolerance for the double-precision predicates on the hot path. Constructed points
/// (circle crossings, lens corners) carry a few ulps of rounding; a predicate that is exact on
/// them would reject points that are "on" a circle by construction (docs/math.md section 8 "Numerical
/// pitfalls"). A point is taken to be in a disk when |p - c| <= R (1 + kRelTol) + kAbsTol.
inline constexpr double kRelTol = 1e-9;
inline constexpr double kAbsTol = 1e-9;  // metres

inline double slack(double radius) { return radius * kRelTol + kAbsTol; }

}  // namespace cellfly::geometry
