#include "corner_record.hpp"

#include "cellfly/geometry/huge_pages.hpp"

namespace cellfly::core::global {

std::vector<CornerRecord> corner_records(const geometry::CornerGraph& graph,
                                         const std::vector<std::array<int, 2>>& components) {
  const std::size_t n = graph.corner_count();
  std::vector<CornerRecord> records;
  geometry::reserve_in_huge_pages(records, n + 1);
  for (std::size_t c = 0; c < n; ++c) {
    records.push_back({graph.corners[c], components[c], graph.offsets[c], graph.free_angle[c]});
  }
  records.push_back({{0.0, 0.0}, {-1, -1}, graph.offsets[n], 0.0F});
  return records;
}

}  // namespace cellfly::core::global
