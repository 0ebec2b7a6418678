#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cellfly/core/input/opencellid.hpp"
#include "flat_index_set.hpp"

namespace cellfly::core {

/// Merges cells into sites: a cell within `distance` (great-circle metres, to 1e-6 relative
/// at these distances) of a site's first cell joins that site (the nearest such), otherwise
/// it founds one. A site sits at the mean position of its cells. Joining compares with the
/// first cell only, so sites never chain along a row of cells; the result depends on the
/// order of the cells, which is the file's.
class SiteMerger {
 public:
  explicit SiteMerger(double distance);

  void add(std::string id, Vec2 lonlat, std::uint32_t range);
  /// The sites, in the order of their first cell; the merger is empty afterwards.
  std::vector<CellSite> take_sites();

 private:
  struct Founder {
    double x, y, z;              // on the sphere, metres
    std::uint64_t cell;          // its grid cell, packed
    Vec2 lonlat;                 // the first cell's
    Vec2 offset_sum{0.0, 0.0};   // of the cells' lon/lat from the first's, degrees
    std::uint32_t next = kNone;  // the next founder in the same grid cell
  };
  static constexpr std::uint32_t kNone = FlatIndexSet::kNone;
  // The grid cell of coordinates (gx, gy, gz), 21 bits each.
  static std::uint64_t pack(std::int64_t gx, std::int64_t gy, std::int64_t gz);
  std::uint32_t first_in(std::uint64_t cell) const;

  double distance_;
  double cell_;  // grid spacing, m
  std::vector<CellSite> sites_;
  std::vector<Founder> founders_;
  FlatIndexSet grid_;  // of the founders heading each grid cell's list
};

}  // namespace cellfly::core
