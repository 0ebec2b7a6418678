#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "cellfly/geometry/coverage_decomposition.hpp"

namespace cellfly::geometry {

/// One portal as seen from one of its two cells: what a visibility sweep entering the cell
/// needs of it, in one cache line.
struct alignas(64) CellSide {
  Vec2 end0{0.0, 0.0};
  Vec2 end1{0.0, 0.0};
  double length = 0.0;
  int next = -1;     ///< the cell across it
  int twin = -1;     ///< the index of the same portal, seen from `next`, in CellSides::sides
  int corner0 = -1;  ///< corner id at end0, or -1
  int corner1 = -1;
  int next_begin = 0;  ///< where the sides of `next` begin in CellSides::sides
  int next_sides = 0;  ///< how many sides `next` has (1: a dead end)

  /// end0 + s (end1 - end0), exactly end0 / end1 at s = 0 / 1 (as Portal::point).
  [[nodiscard]] Vec2 point(double s) const {
    if (s <= 0.0) return end0;
    if (s >= 1.0) return end1;
    return end0 + s * (end1 - end0);
  }
};

/// A decomposition's portals listed cell by cell, each portal twice (once from each cell), so
/// that a sweep reads a cell's sides from one contiguous block instead of gathering its
/// portals; the cells' blocks are laid out in Z-order of their stations, so that neighbouring
/// cells, which a sweep visits one after the other, are near in memory.
struct CellSides {
  struct Row {
    int begin = 0;
    int count = 0;
  };
  std::vector<Row> rows;  ///< sides of cell c: sides[rows[c].begin .. + rows[c].count), in portal-row order
  std::vector<CellSide> sides;

  [[nodiscard]] std::span<const CellSide> of(int cell) const {
    const Row& r = rows[static_cast<std::size_t>(cell)];
    return {sides.data() + r.begin, static_cast<std::size_t>(r.count)};
  }
  [[nodiscard]] std::size_t memory_bytes() const {
    return rows.capacity() * sizeof(Row) + sides.capacity() * sizeof(CellSide);
  }
};

/// The cells of `dec` in Z-order of their stations' centres.
std::vector<int> cells_in_z_order(const CoverageDecomposition& dec);

/// The sides of every cell of `dec`; corner_of_end[2 * portal + end] names the corner at each
/// portal end (or -1).
CellSides cell_sides(const CoverageDecomposition& dec, const std::vector<int>& corner_of_end);

}  // namespace cellfly::geometry
