#include "cellfly/geometry/disjoint_sets.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cellfly::geometry {
namespace {

TEST(DisjointSets, EachElementStartsAlone) {
  DisjointSets s(4);
  ASSERT_EQ(s.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.find(i), i);
}

// {0, 1, 2} by two joins, {3, 4} by one, 5 alone; the second set's representative is the
// element it was joined into.
TEST(DisjointSets, JoinsMergeSetsTransitively) {
  DisjointSets s(6);
  s.join_into(0, 1);
  s.join_into(2, 0);
  s.join_into(3, 4);
  EXPECT_EQ(s.find(0), s.find(2));
  EXPECT_EQ(s.find(1), s.find(2));
  EXPECT_EQ(s.find(3), 4);
  EXPECT_NE(s.find(0), s.find(3));
  EXPECT_EQ(s.find(5), 5);
  s.join_into(4, 2);  // now one set of five
  EXPECT_EQ(s.find(3), s.find(1));
  EXPECT_NE(s.find(5), s.find(0));
}

// Sets {0, 3}, {1}, {2, 4}: numbered 0, 1, 2 in the order of their first elements.
TEST(DisjointSets, LabelsNumberSetsByFirstElement) {
  DisjointSets s(5);
  s.join_into(3, 0);
  s.join_into(2, 4);
  int count = -1;
  const std::vector<int> labels = s.labels(count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(labels, (std::vector<int>{0, 1, 2, 0, 2}));
  DisjointSets empty(0);
  EXPECT_TRUE(empty.labels(count).empty());
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace cellfly::geometry
