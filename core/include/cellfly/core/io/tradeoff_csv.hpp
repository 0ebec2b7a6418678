#pragma once

#include <string>

#include "cellfly/core/energy/time_energy_tradeoff.hpp"

namespace cellfly::core {

/// The Pareto boundary as CSV: '#' comment lines (the context given, the path length, the
/// two optimal speeds), then columns speed (m/s), time (s), energy (J), one row per sample
/// from Vmax down to V_mr. Numbers are written in shortest round-trip form.
std::string tradeoff_csv(const TimeEnergyTradeoff& tradeoff, const std::string& context = "");

}  // namespace cellfly::core
