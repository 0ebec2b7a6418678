#include "cellfly/core/link_budget.hpp"

#include <cmath>

namespace cellfly::core {

std::optional<double> LinkBudget::coverage_radius() const {
  const double gamma0 = std::pow(10.0, snr_ref_db / 10.0);
  const double s_min = std::pow(10.0, snr_min_db / 10.0);
  const double dh = uav_altitude - gbs_height;
  const double radicand = gamma0 / s_min - dh * dh;
  if (!(radicand > 0.0) || !std::isfinite(radicand)) return std::nullopt;
  return std::sqrt(radicand);
}

}  // namespace cellfly::core
