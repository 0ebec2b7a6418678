#include "cellfly/core/aerial_channel.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace cellfly::core {

namespace {

// TR 36.777 Table B-1 writes the aerial LoS probability in one form for all three scenarios:
// 1 up to d1, then d1 / d2d + exp(-d2d / p1) (1 - d1 / d2d).
double los_beyond(double d2d, double d1, double p1) {
  if (d2d <= d1) return 1.0;
  return d1 / d2d + std::exp(-d2d / p1) * (1.0 - d1 / d2d);
}

std::string format(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

std::string_view to_string(Channel c) {
  switch (c) {
    case Channel::FreeSpace: return "free-space";
    case Channel::RmaAv: return "rma-av";
    case Channel::UmaAv: return "uma-av";
    case Channel::UmiAv: return "umi-av";
  }
  return "?";
}

std::optional<Channel> parse_channel(std::string_view name) {
  std::string lower(name);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const Channel c : {Channel::FreeSpace, Channel::RmaAv, Channel::UmaAv, Channel::UmiAv}) {
    if (lower == to_string(c)) return c;
  }
  return std::nullopt;
}

double free_space_path_loss_db(double d3d, double fc_ghz) {
  return 20.0 * std::log10(40.0 * std::numbers::pi * d3d * fc_ghz / 3.0);
}

std::optional<HeightRange> valid_heights(Channel c) {
  switch (c) {
    case Channel::FreeSpace: return std::nullopt;
    case Channel::RmaAv: return HeightRange{10.0, 300.0};
    case Channel::UmaAv:
    case Channel::UmiAv: return HeightRange{22.5, 300.0};
  }
  return std::nullopt;
}

double max_horizontal_distance(Channel c) {
  switch (c) {
    case Channel::FreeSpace: return std::numeric_limits<double>::infinity();
    case Channel::RmaAv: return 10'000.0;
    case Channel::UmaAv:
    case Channel::UmiAv: return 4'000.0;
  }
  return 0.0;
}

std::optional<std::string> height_error(Channel c, double h_ut) {
  const auto range = valid_heights(c);
  if (!range || (h_ut > range->above && h_ut <= range->at_most)) return std::nullopt;
  std::string terrestrial = c == Channel::RmaAv ? "RMa" : c == Channel::UmaAv ? "UMa" : "UMi";
  std::string text = "link.model \"" + std::string(to_string(c)) + "\" is defined for UAV heights " +
                     format(range->above) + " m < uav_altitude <= " + format(range->at_most) +
                     " m (TR 36.777 Table B-2), got " + format(h_ut) + " m";
  if (h_ut <= range->above && h_ut >= 1.5) {
    text += "; below that the report uses the terrestrial " + terrestrial +
            " model of TR 38.901, which cellfly does not implement";
  }
  return text;
}

// TR 36.777 Table B-1: the aerial formula for RMa-AV at 10 < h <= 40 m (P_LOS = 1 above), UMa-AV at
// 22.5 < h <= 100 m (P_LOS = 1 above) and UMi-AV at 22.5 < h <= 300 m.
double los_probability(Channel c, double d2d, double h_ut) {
  const double lh = std::log10(h_ut);
  switch (c) {
    case Channel::FreeSpace: return 1.0;
    case Channel::RmaAv:
      if (h_ut > 40.0) return 1.0;
      return los_beyond(d2d, std::max(1350.8 * lh - 1602.0, 18.0), std::max(15021.0 * lh - 16053.0, 1000.0));
    case Channel::UmaAv:
      if (h_ut > 100.0) return 1.0;
      return los_beyond(d2d, std::max(460.0 * lh - 700.0, 18.0), 4300.0 * lh - 3800.0);
    case Channel::UmiAv: return los_beyond(d2d, std::max(294.05 * lh - 432.94, 18.0), 233.98 * lh - 0.95);
  }
  return 1.0;
}

// TR 36.777 Table B-2, LoS rows.
double los_path_loss_db(Channel c, double d3d, double h_ut, double fc_ghz) {
  const double lh = std::log10(h_ut);
  const double ld = std::log10(d3d);
  switch (c) {
    case Channel::FreeSpace: return free_space_path_loss_db(d3d, fc_ghz);
    case Channel::RmaAv:
      return std::max(23.9 - 1.8 * lh, 20.0) * ld + 20.0 * std::log10(40.0 * std::numbers::pi * fc_ghz / 3.0);
    case Channel::UmaAv: return 28.0 + 22.0 * ld + 20.0 * std::log10(fc_ghz);
    case Channel::UmiAv:
      return std::max(free_space_path_loss_db(d3d, fc_ghz), 30.9 + (22.25 - 0.5 * lh) * ld + 20.0 * std::log10(fc_ghz));
  }
  return 0.0;
}

// TR 36.777 Table B-2, NLoS rows (UMa-AV's NLoS has no max with LoS in the report).
double nlos_path_loss_db(Channel c, double d3d, double h_ut, double fc_ghz) {
  const double lh = std::log10(h_ut);
  const double ld = std::log10(d3d);
  switch (c) {
    case Channel::FreeSpace: return free_space_path_loss_db(d3d, fc_ghz);
    case Channel::RmaAv:
      return std::max(los_path_loss_db(c, d3d, h_ut, fc_ghz),
                      -12.0 + (35.0 - 5.3 * lh) * ld + 20.0 * std::log10(40.0 * std::numbers::pi * fc_ghz / 3.0));
    case Channel::UmaAv:
      return -17.5 + (46.0 - 7.0 * lh) * ld + 20.0 * std::log10(40.0 * std::numbers::pi * fc_ghz / 3.0);
    case Channel::UmiAv:
      return std::max(los_path_loss_db(c, d3d, h_ut, fc_ghz),
                      32.4 + (43.2 - 7.6 * lh) * ld + 20.0 * std::log10(fc_ghz));
  }
  return 0.0;
}

// TR 36.777 Table B-2, the shadow-fading column.
double los_shadow_sigma_db(Channel c, double h_ut) {
  switch (c) {
    case Channel::FreeSpace: return 0.0;
    case Channel::RmaAv: return 4.2 * std::exp(-0.0046 * h_ut);
    case Channel::UmaAv: return 4.64 * std::exp(-0.0066 * h_ut);
    case Channel::UmiAv: return std::max(5.0 * std::exp(-0.01 * h_ut), 2.0);
  }
  return 0.0;
}

double nlos_shadow_sigma_db(Channel c, double /*h_ut*/) {
  switch (c) {
    case Channel::FreeSpace: return 0.0;
    case Channel::RmaAv:
    case Channel::UmaAv: return 6.0;
    case Channel::UmiAv: return 8.0;
  }
  return 0.0;
}

}  // namespace cellfly::core
