#include "cellfly/geometry/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace cellfly::geometry {
namespace {

TEST(HugePages, ReserveGivesTheCapacityAndKeepsTheContents) {
  std::vector<std::uint64_t> v{1, 2, 3};
  reserve_in_huge_pages(v, std::size_t{1} << 20);  // 8 MiB: spans whole huge pages
  ASSERT_GE(v.capacity(), std::size_t{1} << 20);
  EXPECT_EQ(v, (std::vector<std::uint64_t>{1, 2, 3}));
  v.resize(std::size_t{1} << 20, 7);  // the advised memory is ordinary memory
  EXPECT_EQ(v.back(), 7u);
  EXPECT_EQ(v[2], 3u);
}

TEST(HugePages, AdviceOnSmallOrUnalignedRangesIsHarmless) {
  std::vector<char> small(100, 'x');
  advise_huge_pages(small.data(), small.size());
  advise_huge_pages(small.data() + 1, 0);
  advise_huge_pages(nullptr, 0);
  EXPECT_EQ(small[99], 'x');
}

}  // namespace
}  // namespace cellfly::geometry
