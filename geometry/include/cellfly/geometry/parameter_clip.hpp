#pragma once

#include <algorithm>

namespace cellfly::geometry {

/// Restricts [lo, hi] to the parameters s in [0, 1] where the linear function
/// f0 + s (f1 - f0) is non-negative (empty, lo > hi, when it is negative at both ends): the
/// part of a segment on one side of a line, with f the signed distances of its ends.
inline void keep_non_negative(double& lo, double& hi, double f0, double f1) {
  const bool in0 = f0 >= 0.0;
  const bool in1 = f1 >= 0.0;
  if (in0 && in1) return;
  if (!in0 && !in1) {
    lo = 1.0;
    hi = 0.0;
    return;
  }
  const double s = -f0 / (f1 - f0);
  if (in1) {
    lo = std::max(lo, s);
  } else {
    hi = std::min(hi, s);
  }
}

}  // namespace cellfly::geometry
