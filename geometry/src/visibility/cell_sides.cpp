#include "cellfly/geometry/cell_sides.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "cellfly/geometry/huge_pages.hpp"

namespace cellfly::geometry {

namespace {

// Interleaves the bits of x and y (x in the even bits).
std::uint32_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffffU;
    v = (v | (v << 8U)) & 0x00ff00ffU;
    v = (v | (v << 4U)) & 0x0f0f0f0fU;
    v = (v | (v << 2U)) & 0x33333333U;
    v = (v | (v << 1U)) & 0x55555555U;
    return v;
  };
  return spread(x) | (spread(y) << 1U);
}

}  // namespace

std::vector<int> cells_in_z_order(const CoverageDecomposition& dec) {
  const std::size_t cells = dec.cell_count();
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = x0;
  double x1 = -x0;
  double y1 = -x0;
  for (std::size_t c = 0; c < cells; ++c) {
    const Vec2& g = dec.disks[c].center;
    x0 = std::min(x0, g.x());
    y0 = std::min(y0, g.y());
    x1 = std::max(x1, g.x());
    y1 = std::max(y1, g.y());
  }
  const double scale = 65535.0 / std::max({x1 - x0, y1 - y0, 1e-300});
  std::vector<std::pair<std::uint32_t, int>> keyed(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const Vec2& g = dec.disks[c].center;
    keyed[c] = {
        morton(static_cast<std::uint32_t>((g.x() - x0) * scale), static_cast<std::uint32_t>((g.y() - y0) * scale)),
        static_cast<int>(c)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> order(cells);
  for (std::size_t k = 0; k < cells; ++k) order[k] = keyed[k].second;
  return order;
}

CellSides cell_sides(const CoverageDecomposition& dec, const std::vector<int>& corner_of_end) {
  CellSides out;
  const std::size_t cells = dec.cell_count();
  const std::vector<int> order = cells_in_z_order(dec);
  out.rows.resize(cells);
  int at = 0;
  for (int c : order) {
    const int count = static_cast<int>(dec.portals_of(c).size());
    out.rows[static_cast<std::size_t>(c)] = {at, count};
    at += count;
  }
  reserve_in_huge_pages(out.sides, static_cast<std::size_t>(at));
  out.sides.resize(static_cast<std::size_t>(at));
  // Where each portal sits among the sides of its two cells.
  std::vector<int> at_a(dec.portals.size(), -1);
  std::vector<int> at_b(dec.portals.size(), -1);
  for (int c : order) {
    const std::span<const int> row = dec.portals_of(c);
    for (std::size_t j = 0; j < row.size(); ++j) {
      const auto k = static_cast<std::size_t>(row[j]);
      (dec.portals[k].cell_a == c ? at_a : at_b)[k] = out.rows[static_cast<std::size_t>(c)].begin + static_cast<int>(j);
    }
  }
  // Filled in layout order, one cell's block after the other.
  for (int c : order) {
    const std::span<const int> row = dec.portals_of(c);
    CellSide* block = out.sides.data() + out.rows[static_cast<std::size_t>(c)].begin;
    for (std::size_t j = 0; j < row.size(); ++j) {
      const auto k = static_cast<std::size_t>(row[j]);
      const Portal& p = dec.portals[k];
      const int next = p.other(c);
      const CellSides::Row& next_row = out.rows[static_cast<std::size_t>(next)];
      CellSide& s = block[j];
      s.end0 = p.end0;
      s.end1 = p.end1;
      s.length = p.length();
      s.next = next;
      s.twin = p.cell_a == c ? at_b[k] : at_a[k];
      s.corner0 = corner_of_end[2 * k];
      s.corner1 = corner_of_end[2 * k + 1];
      s.next_begin = next_row.begin;
      s.next_sides = next_row.count;
    }
  }
  return out;
}

}  // namespace cellfly::geometry
