#pragma once

#include <Eigen/Core>

namespace cellfly::geometry {

/// Points and vectors in the horizontal plane, metres.
using Vec2 = Eigen::Vector2d;

/// z-component of the 3D cross product: > 0 when b is counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace cellfly::geometry
