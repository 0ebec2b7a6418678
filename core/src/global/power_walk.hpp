#pragma once

#include <vector>

#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::core::global::detail {

using geometry::Vec2;

/// The power cells a straight leg p -> q passes through, in order, and the points where it
/// crosses from one to the next (on their portal): the nearest-GBS association along the leg.
struct LegCells {
  std::vector<int> cells;       ///< first the cell the leg starts in
  std::vector<Vec2> crossings;  ///< cells.size() - 1 points
};

/// Of the cells whose closure holds p (`candidates`), the one the leg p -> q enters: least
/// power at p, ties broken by the power's rate of change along the leg.
int entering_cell(const geometry::CoverageDecomposition& dec, const std::vector<int>& candidates, const Vec2& p,
                  const Vec2& q, double tol);

/// Walks the leg from `cell` (which holds p) through the power diagram. Returns false when the
/// leg leaves the coverage (its disk ends before the next portal, or it crosses a radical
/// axis off the portal); `out` then holds the cells walked so far.
bool walk_leg(const geometry::CoverageDecomposition& dec, int cell, const Vec2& p, const Vec2& q, double tol,
              LegCells& out);

}  // namespace cellfly::core::global::detail
