#include "cellfly/geometry/cell_sides.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <vector>

#include "core/support/seeded_property.hpp"
#include "support/uniform_in.hpp"

namespace cellfly::geometry {
namespace {

using cellfly::testing::uniform_in;

TEST(CellSides, CellsComeInZOrderOfTheirStations) {
  // Four touching disks on a square, listed out of order: Z-order visits (0,0), (1,0), (0,1), (1,1).
  const std::vector<Disk> disks = {
      {{800.0, 800.0}, 500.0}, {{0.0, 0.0}, 500.0}, {{0.0, 800.0}, 500.0}, {{800.0, 0.0}, 500.0}};
  const CoverageDecomposition dec = decompose_coverage(disks);
  EXPECT_EQ(cells_in_z_order(dec), (std::vector<int>{1, 3, 2, 0}));
}

TEST(CellSidesProperty, EachCellListsItsPortalsAndEachSideItsTwin) {
  cellfly::testing::check_seeded(
      [] {
        const int n = *uniform_in(1, 40);
        const int side = *uniform_in(1000, 6001);
        std::vector<Disk> disks;
        for (int i = 0; i < n; ++i) {
          disks.push_back({{static_cast<double>(*uniform_in(0, side)), static_cast<double>(*uniform_in(0, side))},
                           static_cast<double>(*uniform_in(200, 800))});
        }
        const CoverageDecomposition dec = decompose_coverage(disks);
        std::vector<int> corner_of_end(2 * dec.portals.size());
        for (std::size_t k = 0; k < corner_of_end.size(); ++k)
          corner_of_end[k] = static_cast<int>(k % 3 == 0 ? -1 : 7 * k);
        const CellSides sides = cell_sides(dec, corner_of_end);
        RC_ASSERT(sides.rows.size() == dec.cell_count());
        std::vector<int> used(sides.sides.size(), 0);
        for (std::size_t c = 0; c < dec.cell_count(); ++c) {
          const std::span<const int> portals = dec.portals_of(static_cast<int>(c));
          const std::span<const CellSide> row = sides.of(static_cast<int>(c));
          RC_ASSERT(row.size() == portals.size());
          for (std::size_t j = 0; j < row.size(); ++j) {
            const auto k = static_cast<std::size_t>(portals[j]);
            const Portal& p = dec.portals[k];
            const CellSide& s = row[j];
            ++used[static_cast<std::size_t>(sides.rows[c].begin) + j];
            RC_ASSERT(s.end0 == p.end0);
            RC_ASSERT(s.end1 == p.end1);
            RC_ASSERT(s.length == p.length());
            RC_ASSERT(s.next == p.other(static_cast<int>(c)));
            RC_ASSERT(s.corner0 == corner_of_end[2 * k]);
            RC_ASSERT(s.corner1 == corner_of_end[2 * k + 1]);
            const CellSides::Row& next = sides.rows[static_cast<std::size_t>(s.next)];
            RC_ASSERT(s.next_begin == next.begin);
            RC_ASSERT(s.next_sides == next.count);
            // The twin is the same portal among the next cell's sides, pointing back.
            RC_ASSERT(s.twin >= next.begin && s.twin < next.begin + next.count);
            const CellSide& t = sides.sides[static_cast<std::size_t>(s.twin)];
            RC_ASSERT(t.next == static_cast<int>(c));
            RC_ASSERT(t.end0 == s.end0 && t.end1 == s.end1);
            RC_ASSERT(sides.sides[static_cast<std::size_t>(t.twin)].end0 == s.end0);
            RC_ASSERT(t.twin == sides.rows[c].begin + static_cast<int>(j));
          }
        }
        RC_ASSERT(std::all_of(used.begin(), used.end(), [](int u) { return u == 1; }));  // the rows tile the sides
        std::vector<int> order = cells_in_z_order(dec);
        std::sort(order.begin(), order.end());
        for (std::size_t c = 0; c < order.size(); ++c) RC_ASSERT(order[c] == static_cast<int>(c));
      },
      4310, 200);
}

}  // namespace
}  // namespace cellfly::geometry
