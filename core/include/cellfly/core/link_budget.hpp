#pragma once

#include <optional>

#include "cellfly/core/aerial_channel.hpp"

namespace cellfly::core {

/// The transmit side of a budget in physical units, when a file gives it instead of gamma0:
/// gamma0 = P + G - N - PL_fs(1 m), N = -174 dBm/Hz + 10 log10(B) + NF (docs/math.md section 1).
struct TransmitPower {
  double tx_power_dbm = 46.0;     ///< P
  double antenna_gain_dbi = 0.0;  ///< G, towards the UAV (no downtilt pattern)
  double noise_figure_db = 9.0;   ///< NF of the UAV's receiver
  double bandwidth_mhz = 10.0;    ///< B

  [[nodiscard]] double noise_dbm() const;
  /// gamma0 in dB: the SNR at 1 m in free space at carrier fc_ghz.
  [[nodiscard]] double snr_ref_db(double fc_ghz) const;

  auto operator<=>(const TransmitPower&) const = default;
};

/// One station's link: the SNR it gives at horizontal distance d, and the coverage radius that
/// follows (docs/math.md section 1 "Model" and 1b "3GPP aerial channels").
///
/// FreeSpace (the paper's): snr(d) = gamma0 / (d^2 + (H - Hg)^2), radius where snr = s_min
/// times the margin. The 3GPP models: snr_dB(d) = gamma0_dB + PL_fs(1 m) - PL(d) - X with
/// log-normal shadowing X and a line of sight with probability P_LOS(d); the radius is the
/// first distance where P(snr >= s_min + margin) falls below coverage_probability.
struct LinkBudget {
  Channel channel = Channel::FreeSpace;
  double snr_ref_db = 80.0;            ///< gamma0 = P beta0 / sigma^2 at 1 m (free space at carrier_ghz), dB
  double snr_min_db = 25.9;            ///< s_min, dB
  double uav_altitude = 90.0;          ///< H, m
  double gbs_height = 12.5;            ///< Hg, m
  double carrier_ghz = 2.0;            ///< fc: the 3GPP path losses and the conversion of `power`
  double margin_db = 0.0;              ///< kept inside the threshold: the radius holds snr >= s_min + margin
  double coverage_probability = 0.95;  ///< 3GPP models: the probability the radius guarantees
  std::optional<TransmitPower> power;  ///< when the budget was given in physical units (snr_ref_db follows from it)

  /// The median SNR (dB) at horizontal distance d: exact for FreeSpace; for the 3GPP models
  /// without shadowing, averaged in dB over LoS and NLoS with P_LOS(d).
  [[nodiscard]] double snr_db(double d) const;
  /// P(snr >= s_min + margin) at horizontal distance d: 1 or 0 for FreeSpace.
  [[nodiscard]] double coverage_probability_at(double d) const;
  /// FreeSpace: dmax = sqrt(gamma0 / (s_min 10^(margin/10)) - (H - Hg)^2). The 3GPP models:
  /// sup{d : P(d') >= coverage_probability for all d' <= d}, at most max_horizontal_distance.
  /// Nothing when there is no coverage at all at the UAV's altitude.
  [[nodiscard]] std::optional<double> coverage_radius() const;

  auto operator<=>(const LinkBudget&) const = default;
};

}  // namespace cellfly::core
