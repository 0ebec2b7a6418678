// Cutting lon/lat lines and rings at the antimeridian (RFC 7946 section 3.1.9), on hand-made
// inputs whose cut points are worked out in the comments.

#include <gtest/gtest.h>

#include <vector>

#include "io/antimeridian_split.hpp"

namespace cellfly::core {
namespace {

using Points = std::vector<Vec2>;

void expect_points(const Points& got, const Points& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x(), want[i].x(), 1e-12) << "point " << i;
    EXPECT_NEAR(got[i].y(), want[i].y(), 1e-12) << "point " << i;
  }
}

TEST(AntimeridianSplit, AnEastwardStepIsCutAtTheInterpolatedLatitude) {
  // 179.9 -> -179.9 is 0.2 degrees east over 180: half-way, at lat (-17 + -16.9) / 2 = -16.95.
  const auto pieces = split_line_at_antimeridian({{179.9, -17.0}, {-179.9, -16.9}, {-179.8, -16.9}});
  ASSERT_EQ(pieces.size(), 2u);
  expect_points(pieces[0], {{179.9, -17.0}, {180.0, -16.95}});
  expect_points(pieces[1], {{-180.0, -16.95}, {-179.9, -16.9}, {-179.8, -16.9}});
}

TEST(AntimeridianSplit, AWestwardStepAndASecondCrossing) {
  // -179.5 -> 179.5 goes 1 degree west: at -180 after half of it, lat 11; back east at lat 13.
  const auto pieces = split_line_at_antimeridian({{-179.5, 10.0}, {179.5, 12.0}, {-179.5, 14.0}});
  ASSERT_EQ(pieces.size(), 3u);
  expect_points(pieces[0], {{-179.5, 10.0}, {-180.0, 11.0}});
  expect_points(pieces[1], {{180.0, 11.0}, {179.5, 12.0}, {180.0, 13.0}});
  expect_points(pieces[2], {{-180.0, 13.0}, {-179.5, 14.0}});
}

TEST(AntimeridianSplit, ALineThatDoesNotCrossIsOnePiece) {
  const Points line{{10.0, 0.0}, {20.0, 1.0}, {179.0, 2.0}, {180.0, 2.0}};
  const auto pieces = split_line_at_antimeridian(line);
  ASSERT_EQ(pieces.size(), 1u);
  expect_points(pieces[0], line);
}

TEST(AntimeridianSplit, ARingIsCutIntoItsWestAndEastParts) {
  // The square 179..181 (= -179) by 0..1, counter-clockwise: west part 179..180, east part -180..-179.
  const auto parts =
      split_ring_at_antimeridian({{179.0, 0.0}, {-179.0, 0.0}, {-179.0, 1.0}, {179.0, 1.0}, {179.0, 0.0}});
  ASSERT_EQ(parts.size(), 2u);
  expect_points(parts[0], {{179.0, 0.0}, {180.0, 0.0}, {180.0, 1.0}, {179.0, 1.0}, {179.0, 0.0}});
  expect_points(parts[1], {{-180.0, 0.0}, {-179.0, 0.0}, {-179.0, 1.0}, {-180.0, 1.0}, {-180.0, 0.0}});
}

TEST(AntimeridianSplit, ARingStartingEastOfTheAntimeridian) {
  // The same square from (-179, 0): north, west over 180, south, east over 180.
  const auto parts =
      split_ring_at_antimeridian({{-179.0, 0.0}, {-179.0, 1.0}, {179.0, 1.0}, {179.0, 0.0}, {-179.0, 0.0}});
  ASSERT_EQ(parts.size(), 2u);
  expect_points(parts[0], {{180.0, 1.0}, {179.0, 1.0}, {179.0, 0.0}, {180.0, 0.0}, {180.0, 1.0}});
  expect_points(parts[1], {{-179.0, 0.0}, {-179.0, 1.0}, {-180.0, 1.0}, {-180.0, 0.0}, {-179.0, 0.0}});
}

TEST(AntimeridianSplit, RingsThatCannotOrNeedNotBeCutComeBackAsTheyAre) {
  const Points inside{{10.0, 0.0}, {11.0, 0.0}, {11.0, 1.0}, {10.0, 0.0}};
  ASSERT_EQ(split_ring_at_antimeridian(inside).size(), 1u);
  expect_points(split_ring_at_antimeridian(inside)[0], inside);
  // Around the north pole: the longitudes wind once round (0, 120, 240, 360), no meridian cuts it in two.
  const Points polar{{0.0, 80.0}, {120.0, 80.0}, {-120.0, 80.0}, {0.0, 80.0}};
  ASSERT_EQ(split_ring_at_antimeridian(polar).size(), 1u);
  expect_points(split_ring_at_antimeridian(polar)[0], polar);
}

}  // namespace
}  // namespace cellfly::core
