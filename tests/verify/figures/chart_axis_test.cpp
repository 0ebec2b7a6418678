#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/verify/figures/chart_axis.hpp"

namespace cellfly::verify {
namespace {

std::vector<double> values(const std::vector<Tick>& ticks, bool labelled_only) {
  std::vector<double> v;
  for (const Tick& t : ticks) {
    if (!labelled_only || !t.label.empty()) v.push_back(t.value);
  }
  return v;
}

std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> v;
  for (const Tick& t : ticks) {
    if (!t.label.empty()) v.push_back(t.label);
  }
  return v;
}

void expect_values(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * (1.0 + std::abs(want[i]))) << i;
}

// raw step = span / 5, rounded to 1, 2 or 5 x 10^k (thresholds 1.5, 3, 7 on the mantissa).
TEST(NiceStep, RoundsToOneTwoFive) {
  EXPECT_DOUBLE_EQ(nice_step(10.0), 2.0);   // raw 2
  EXPECT_DOUBLE_EQ(nice_step(0.74), 0.1);   // raw 0.148
  EXPECT_DOUBLE_EQ(nice_step(50.0), 10.0);  // raw 10
  EXPECT_DOUBLE_EQ(nice_step(30.0), 5.0);   // raw 6
  EXPECT_DOUBLE_EQ(nice_step(2.4), 0.5);    // raw 0.48
  EXPECT_DOUBLE_EQ(nice_step(40.0), 10.0);  // raw 8
  EXPECT_THROW((void)nice_step(0.0), std::invalid_argument);
}

TEST(LinearTicks, HandComputed) {
  const auto a = linear_ticks(0.0, 10.0);
  expect_values(values(a, false), {0, 2, 4, 6, 8, 10});
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));

  const auto b = linear_ticks(0.13, 0.87);
  expect_values(values(b, false), {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8});
  EXPECT_EQ(labels(b).front(), "0.2");

  expect_values(values(linear_ticks(-3.0, 47.0), false), {0, 10, 20, 30, 40});
  EXPECT_EQ(labels(linear_ticks(-1.0, 1.0)), (std::vector<std::string>{"-1.0", "-0.5", "0.0", "0.5", "1.0"}));
}

TEST(LogTicks, DecadesLabelledMinorTicksBetween) {
  const auto a = log_ticks(1.0, 1000.0);
  expect_values(values(a, true), {1, 10, 100, 1000});
  EXPECT_EQ(labels(a), (std::vector<std::string>{"1", "10", "100", "1000"}));
  EXPECT_EQ(a.size(), 4u + 3u * 8u);  // 2..9 in each of three decades

  const auto b = log_ticks(3.0, 4000.0);
  expect_values(values(b, true), {10, 100, 1000});
  EXPECT_EQ(b.size(), 3u + 7u + 8u + 8u + 3u);  // minor: 3..9, 20..90, 200..900, 2000..4000

  EXPECT_EQ(labels(log_ticks(0.01, 1.0)), (std::vector<std::string>{"0.01", "0.1", "1"}));
  EXPECT_EQ(labels(log_ticks(1e-8, 1e-6)), (std::vector<std::string>{"1e-8", "1e-7", "1e-6"}));
}

TEST(LogTicks, LessThanADecadeUsesOneTwoFive) {
  const auto t = log_ticks(2.0, 9.0);
  EXPECT_EQ(labels(t), (std::vector<std::string>{"2", "5"}));
  expect_values(values(t, false), {2, 3, 4, 5, 6, 7, 8, 9});
  EXPECT_THROW((void)log_ticks(0.0, 1.0), std::invalid_argument);
}

TEST(NiceRange, WidensToRoundValues) {
  // Step 0.1 widens to [0.1, 0.9]; that span's step is 0.2, which widens to [0, 1] (stable).
  const auto a = nice_range(AxisScale::Linear, 0.13, 0.87);
  EXPECT_NEAR(a.first, 0.0, 1e-15);
  EXPECT_NEAR(a.second, 1.0, 1e-15);
  // Step 20 widens [33.7, 181.9] to [20, 200]; step 50 then gives [0, 200].
  const auto f = nice_range(AxisScale::Linear, 33.7, 181.9);
  EXPECT_NEAR(f.first, 0.0, 1e-12);
  EXPECT_NEAR(f.second, 200.0, 1e-12);
  const auto b = nice_range(AxisScale::Log, 3.0, 4000.0);
  EXPECT_DOUBLE_EQ(b.first, 1.0);
  EXPECT_DOUBLE_EQ(b.second, 10000.0);
  const auto c = nice_range(AxisScale::Log, 10.0, 10.0);
  EXPECT_DOUBLE_EQ(c.first, 1.0);
  EXPECT_DOUBLE_EQ(c.second, 100.0);
  // Empty span around 5: padded by 0.5, then step 0.2 -> [4.4, 5.6].
  const auto d = nice_range(AxisScale::Linear, 5.0, 5.0);
  EXPECT_NEAR(d.first, 4.4, 1e-12);
  EXPECT_NEAR(d.second, 5.6, 1e-12);
  // Already round: unchanged.
  const auto e = nice_range(AxisScale::Linear, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(e.first, 0.0);
  EXPECT_DOUBLE_EQ(e.second, 10.0);
}

TEST(ChartAxis, LinearMapping) {
  const ChartAxis x(AxisScale::Linear, 0.0, 10.0, 100.0, 600.0);
  EXPECT_DOUBLE_EQ(x.to_px(0.0), 100.0);
  EXPECT_DOUBLE_EQ(x.to_px(5.0), 350.0);
  EXPECT_DOUBLE_EQ(x.to_px(10.0), 600.0);
  EXPECT_DOUBLE_EQ(x.to_px(12.0), 700.0);  // outside: extrapolated, the chart clips
  // A y axis: lo at the bottom.
  const ChartAxis y(AxisScale::Linear, 0.0, 100.0, 400.0, 40.0);
  EXPECT_DOUBLE_EQ(y.to_px(25.0), 310.0);
}

TEST(ChartAxis, LogMapping) {
  const ChartAxis x(AxisScale::Log, 1.0, 1000.0, 0.0, 300.0);
  EXPECT_NEAR(x.to_px(10.0), 100.0, 1e-12);
  EXPECT_NEAR(x.to_px(100.0), 200.0, 1e-12);
  EXPECT_NEAR(x.to_px(std::sqrt(10.0)), 50.0, 1e-12);
  EXPECT_FALSE(x.drawable(0.0));
  EXPECT_FALSE(x.drawable(-1.0));
  EXPECT_TRUE(x.drawable(1e-3));
  EXPECT_THROW(ChartAxis(AxisScale::Log, 0.0, 1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ChartAxis(AxisScale::Linear, 1.0, 1.0, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace cellfly::verify
