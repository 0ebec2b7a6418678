#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// Seeded start -> goal pairs on a scenario's network, for many-query runs (`cellfly generate
/// --queries`, the network-scale benchmark). Every point is covered: a random station, then a
/// uniform point of its disk. A pair may still be infeasible (different components).

/// Crossings of the network, drawn like generate_instance's start and goal: the goal is the
/// farthest of up to 65 covered points, stopping once one is at least half the diagonal of the
/// stations' bounding box from the start.
std::vector<Query> crossing_queries(const Scenario& scenario, std::size_t count, std::uint64_t seed);

/// Pairs whose goal lies in the disk of a station whose centre is `near`..`far` metres from the
/// start (a UAV mission rather than a crossing). Throws std::invalid_argument when the band is
/// empty or negative, or when no such pair turns up in 100,000 draws for one start (the band
/// does not fit the network).
std::vector<Query> mission_queries(const Scenario& scenario, std::size_t count, double near, double far,
                                   std::uint64_t seed);

}  // namespace cellfly::core
