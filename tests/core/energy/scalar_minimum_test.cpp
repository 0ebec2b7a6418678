#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cellfly/core/energy/scalar_minimum.hpp"

namespace cellfly::core {
namespace {

TEST(FindRoot, CosineOnZeroTwo) {
  EXPECT_NEAR(find_root([](double x) { return std::cos(x); }, 0.0, 2.0), std::numbers::pi / 2.0, 1e-12);
}

TEST(FindRoot, CubeRootOfTwo) {
  EXPECT_NEAR(find_root([](double x) { return x * x * x - 2.0; }, 0.0, 2.0), std::cbrt(2.0), 1e-12);
}

TEST(FindRoot, EndPointZeroAndNoSignChange) {
  EXPECT_EQ(find_root([](double x) { return x - 1.0; }, 1.0, 3.0), 1.0);
  EXPECT_THROW((void)find_root([](double x) { return x * x + 1.0; }, -1.0, 1.0), std::invalid_argument);
}

TEST(MinimiseSmooth, InteriorQuadratic) {
  const ScalarMinimum m = minimise_smooth([](double x) { return (x - 2.0) * (x - 2.0) + 1.0; },
                                          [](double x) { return 2.0 * (x - 2.0); }, 0.0, 5.0);
  EXPECT_NEAR(m.x, 2.0, 1e-9);
  EXPECT_NEAR(m.value, 1.0, 1e-15);
}

TEST(MinimiseSmooth, MinimumOnEitherEnd) {
  auto f = [](double x) { return x; };
  auto df = [](double) { return 1.0; };
  EXPECT_EQ(minimise_smooth(f, df, 1.0, 3.0).x, 1.0);
  EXPECT_EQ(minimise_smooth([](double x) { return -x; }, [](double) { return -1.0; }, 1.0, 3.0).x, 3.0);
}

// sin(x) + x/10 on [0, 12]: local minima where cos x = -1/10 and sin x < 0, i.e.
// x1 = 2 pi - acos(-0.1) (value -0.534) and x1 + 2 pi (value 0.095); f(0) = 0. The global one
// is x1.
TEST(MinimiseSmooth, PicksTheGlobalOfSeveralLocalMinima) {
  const ScalarMinimum m = minimise_smooth([](double x) { return std::sin(x) + 0.1 * x; },
                                          [](double x) { return std::cos(x) + 0.1; }, 0.0, 12.0);
  EXPECT_NEAR(m.x, 2.0 * std::numbers::pi - std::acos(-0.1), 1e-9);
}

TEST(MinimiseSmooth, DegenerateAndEmptyIntervals) {
  auto f = [](double x) { return x * x; };
  auto df = [](double x) { return 2.0 * x; };
  EXPECT_EQ(minimise_smooth(f, df, 4.0, 4.0).x, 4.0);
  EXPECT_THROW((void)minimise_smooth(f, df, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::core
