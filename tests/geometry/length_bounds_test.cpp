// polyline_length_bounds against the length summed in 2000-bit floating point.

#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <random>
#include <vector>

#include "cellfly/geometry/length_bounds.hpp"

namespace cellfly::geometry {
namespace {

using Big =
    boost::multiprecision::number<boost::multiprecision::cpp_bin_float<2000, boost::multiprecision::digit_base_2>,
                                  boost::multiprecision::et_off>;

TEST(LengthBounds, ExactLengthsAreEnclosedTightly) {
  const std::vector<Vec2> pts{{0, 0}, {3, 4}, {3, 4}, {-2, 16}};  // 5 + 0 + 13
  const auto b = polyline_length_bounds(pts);
  EXPECT_LE(b[0], 18.0);
  EXPECT_GE(b[1], 18.0);
  EXPECT_LE(b[1] - b[0], 1e-13);
  const auto none = polyline_length_bounds(std::vector<Vec2>{{1, 1}});
  EXPECT_EQ(none[0], 0.0);
  EXPECT_EQ(none[1], 0.0);
}

TEST(LengthBounds, EncloseTheHighPrecisionSum) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int rep = 0; rep < 200; ++rep) {
    std::vector<Vec2> pts;
    Big sum = 0;
    for (int i = 0; i < 50; ++i) {
      pts.emplace_back(u(rng), u(rng) * (rep % 3 == 0 ? 1e-9 : 1.0));
      if (i > 0) {
        const Big dx = Big(pts[i].x()) - Big(pts[i - 1].x());
        const Big dy = Big(pts[i].y()) - Big(pts[i - 1].y());
        sum += sqrt(dx * dx + dy * dy);
      }
    }
    const auto b = polyline_length_bounds(pts);
    EXPECT_LE(Big(b[0]), sum) << rep;
    EXPECT_GE(Big(b[1]), sum) << rep;
    EXPECT_LE(b[1] - b[0], 1e-12 * b[1]) << rep;
  }
}

}  // namespace
}  // namespace cellfly::geometry
