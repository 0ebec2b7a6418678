#pragma once

#include <vector>

#include "cellfly/core/plan_result.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// The maximal pieces of the polyline outside the union of the disks, in order, merged
/// across waypoints. Whether each stretch is covered is decided exactly
/// (geometry::exact_segment_coverage, no tolerance); where a piece ends inside a segment the
/// end is a root of a quadratic, given as a double, so lengths are approximate to rounding.
/// Durations are at `speed`.
std::vector<OutagePiece> measure_outage_pieces(const std::vector<Disk>& disks, const std::vector<Vec2>& waypoints,
                                               double speed);

/// The report of the pieces: the longest and the total duration, with the limits given.
OutageReport outage_report(const std::vector<Disk>& disks, const std::vector<Vec2>& waypoints, double speed,
                           const OutageLimits& limits);

/// Whether the report meets its limits, to `slack_s` seconds (a check: piece lengths are
/// approximate to rounding).
bool meets_limits(const OutageReport& report, double slack_s = 1e-9);

/// Per piece: whether it lasts at most the largest any one piece may (the max limit, else the
/// total, else zero), to `slack_s` seconds (the same check).
std::vector<bool> pieces_within_max(const OutageReport& report, double slack_s = 1e-9);

}  // namespace cellfly::core
