#include "cellfly/core/link_budget.hpp"

#include <cmath>

namespace cellfly::core {

namespace {

// P(N(0, sigma^2) <= x).
double normal_cdf(double x, double sigma) { return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0))); }

// The step of the scan for the first drop of P(d) below the target (docs/math.md section 1b).
constexpr double kScanStep = 0.5;  // m

}  // namespace

double TransmitPower::noise_dbm() const { return -174.0 + 10.0 * std::log10(bandwidth_mhz * 1e6) + noise_figure_db; }

double TransmitPower::snr_ref_db(double fc_ghz) const {
  return tx_power_dbm + antenna_gain_dbi - noise_dbm() - free_space_path_loss_db(1.0, fc_ghz);
}

double LinkBudget::snr_db(double d) const {
  const double dh = uav_altitude - gbs_height;
  const double d3 = std::sqrt(d * d + dh * dh);
  if (channel == Channel::FreeSpace) return snr_ref_db - 10.0 * std::log10(d3 * d3);
  // gamma0 is the free-space SNR at 1 m, so gamma0 + PL_fs(1 m) is the SNR before path loss.
  const double before_loss = snr_ref_db + free_space_path_loss_db(1.0, carrier_ghz);
  const double p = los_probability(channel, d, uav_altitude);
  return before_loss - p * los_path_loss_db(channel, d3, uav_altitude, carrier_ghz) -
         (1.0 - p) * nlos_path_loss_db(channel, d3, uav_altitude, carrier_ghz);
}

double LinkBudget::coverage_probability_at(double d) const {
  const double target = snr_min_db + margin_db;
  if (channel == Channel::FreeSpace) return snr_db(d) >= target ? 1.0 : 0.0;
  const double dh = uav_altitude - gbs_height;
  const double d3 = std::sqrt(d * d + dh * dh);
  const double before_loss = snr_ref_db + free_space_path_loss_db(1.0, carrier_ghz);
  // snr = before_loss - PL - X >= target  <=>  X <= before_loss - PL - target.
  const double los = normal_cdf(before_loss - los_path_loss_db(channel, d3, uav_altitude, carrier_ghz) - target,
                                los_shadow_sigma_db(channel, uav_altitude));
  const double nlos = normal_cdf(before_loss - nlos_path_loss_db(channel, d3, uav_altitude, carrier_ghz) - target,
                                 nlos_shadow_sigma_db(channel, uav_altitude));
  const double p = los_probability(channel, d, uav_altitude);
  return p * los + (1.0 - p) * nlos;
}

std::optional<double> LinkBudget::coverage_radius() const {
  if (channel == Channel::FreeSpace) {
    const double gamma0 = std::pow(10.0, snr_ref_db / 10.0);
    const double s_min = std::pow(10.0, (snr_min_db + margin_db) / 10.0);
    const double dh = uav_altitude - gbs_height;
    const double radicand = gamma0 / s_min - dh * dh;
    if (!(radicand > 0.0) || !std::isfinite(radicand)) return std::nullopt;
    return std::sqrt(radicand);
  }
  if (!(coverage_probability_at(0.0) >= coverage_probability)) return std::nullopt;
  const double limit = max_horizontal_distance(channel);
  // P(d) need not be monotone (NLoS can have the wider shadowing): the radius is the first
  // drop below the target, found on a 0.5 m grid and then by bisection.
  double good = 0.0;
  while (good < limit) {
    const double next = std::min(good + kScanStep, limit);
    if (coverage_probability_at(next) < coverage_probability) {
      double bad = next;
      for (int i = 0; i < 60 && bad - good > 1e-9 * (1.0 + good); ++i) {
        const double mid = 0.5 * (good + bad);
        (coverage_probability_at(mid) >= coverage_probability ? good : bad) = mid;
      }
      return good;
    }
    good = next;
  }
  return limit;
}

}  // namespace cellfly::core
