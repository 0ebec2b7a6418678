#pragma once

#include <vector>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

/// A line of [lon, lat] positions cut where it crosses longitude +-180, as RFC 7946 section
/// 3.1.9 asks: a step between consecutive positions of more than 180 degrees of longitude goes
/// the short way, over the antimeridian, and is cut there; one piece ends at lon = 180 (or
/// -180) and the next starts at the opposite one, both at the latitude interpolated linearly in
/// longitude across the step. A line that does not cross comes back as its one piece.
std::vector<std::vector<Vec2>> split_line_at_antimeridian(const std::vector<Vec2>& lonlat);

/// A closed ring of [lon, lat] positions (first == last) cut along the antimeridian into the
/// rings of its parts on either side, each closed and in the ring's orientation: its west part
/// (up to lon = 180) first, then its east part (from lon = -180). A ring that does not cross, or
/// one that winds around a pole (it cannot be cut into two along one meridian), comes back as is.
std::vector<std::vector<Vec2>> split_ring_at_antimeridian(const std::vector<Vec2>& ring);

}  // namespace cellfly::core
