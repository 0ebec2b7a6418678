#pragma once

#include <optional>

namespace cellfly::core {

/// LoS link budget of docs/math.md section 1 "Model": snr(d) = gamma0 / (d^2 + (H - Hg)^2).
struct LinkBudget {
  double snr_ref_db = 80.0;    ///< gamma0 = P beta0 / sigma^2 at 1 m, dB
  double snr_min_db = 25.9;    ///< s_min, dB
  double uav_altitude = 90.0;  ///< H, m
  double gbs_height = 12.5;    ///< Hg, m

  /// dmax = sqrt(gamma0 / s_min - (H - Hg)^2), or nothing when the radicand is negative
  /// (no coverage at all at the UAV's altitude).
  [[nodiscard]] std::optional<double> coverage_radius() const;
};

}  // namespace cellfly::core
