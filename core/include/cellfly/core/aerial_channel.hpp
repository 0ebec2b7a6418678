#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cellfly::core {

/// The channel behind a link budget: the paper's free-space line of sight, or one of the
/// aerial-vehicle models of 3GPP TR 36.777 Annex B (docs/math.md section 1b "3GPP aerial channels").
enum class Channel { FreeSpace, RmaAv, UmaAv, UmiAv };

[[nodiscard]] std::string_view to_string(Channel c);
/// "free-space", "rma-av", "uma-av", "umi-av" (case-insensitive); nothing for another name.
[[nodiscard]] std::optional<Channel> parse_channel(std::string_view name);

/// Free-space path loss at 3D distance d3d (m) and carrier fc_ghz, dB: 20 log10(40 pi d3d fc / 3)
/// (4 pi d / lambda with c = 3e8 m/s, as TR 36.777 writes it).
[[nodiscard]] double free_space_path_loss_db(double d3d, double fc_ghz);

/// The UAV heights h_UT (m) for which cellfly evaluates a 3GPP model: (10, 300] for RMa-AV,
/// (22.5, 300] for UMa-AV and UMi-AV (TR 36.777 Table B-2; below those heights the report uses
/// the terrestrial TR 38.901 models, which cellfly does not implement). Nothing for FreeSpace.
struct HeightRange {
  double above;    ///< exclusive lower bound, m
  double at_most;  ///< inclusive upper bound, m
};
[[nodiscard]] std::optional<HeightRange> valid_heights(Channel c);
/// The largest horizontal distance (m) of the model's validity: 10 km for RMa-AV, 4 km for
/// UMa-AV and UMi-AV (TR 36.777 Table B-2). Infinite for FreeSpace.
[[nodiscard]] double max_horizontal_distance(Channel c);
/// Why (c, h_ut) is outside the model's range, one line; nothing when it is inside.
[[nodiscard]] std::optional<std::string> height_error(Channel c, double h_ut);

/// P_LOS(d2d, h_ut), TR 36.777 Table B-1. 1 for FreeSpace.
[[nodiscard]] double los_probability(Channel c, double d2d, double h_ut);
/// Line-of-sight path loss (dB) at 3D distance d3d, TR 36.777 Table B-2.
[[nodiscard]] double los_path_loss_db(Channel c, double d3d, double h_ut, double fc_ghz);
/// Non-line-of-sight path loss (dB), TR 36.777 Table B-2 (UMa-AV: heights up to 100 m, above
/// which P_LOS = 1 and the value is not used).
[[nodiscard]] double nlos_path_loss_db(Channel c, double d3d, double h_ut, double fc_ghz);
/// Standard deviations of the log-normal shadow fading (dB), TR 36.777 Table B-2. 0 for FreeSpace.
[[nodiscard]] double los_shadow_sigma_db(Channel c, double h_ut);
[[nodiscard]] double nlos_shadow_sigma_db(Channel c, double h_ut);

}  // namespace cellfly::core
