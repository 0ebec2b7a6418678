#pragma once

#include <string>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::cli::reproduce {

/// The association sequence by station id, "g0-g3-g1"; "-" when infeasible.
inline std::string sequence_text(const core::Scenario& sc, const core::PlanResult& r) {
  if (!r.feasible() || r.sequence.empty()) return "-";
  std::string s;
  for (int i : r.sequence) s += (s.empty() ? "" : "-") + sc.stations[static_cast<std::size_t>(i)].id;
  return s;
}

}  // namespace cellfly::cli::reproduce
