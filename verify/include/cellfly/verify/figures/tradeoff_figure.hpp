#pragma once

#include <string>

#include "cellfly/core/energy/time_energy_tradeoff.hpp"

namespace cellfly::verify {

/// Energy (kJ) against mission time (s): the Pareto boundary V in [V_mr, Vmax] with its two
/// end points marked, and the dominated constant speeds below V_mr (down to V_mr / 2, dashed)
/// with the minimum-power speed marked when it falls there.
std::string tradeoff_svg(const core::EnergyParams& params, const core::TimeEnergyTradeoff& tradeoff,
                         const std::string& title = "");

}  // namespace cellfly::verify
