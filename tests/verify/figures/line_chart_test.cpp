#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cellfly/verify/figures/line_chart.hpp"
#include "support/xml_check.hpp"

namespace cellfly::verify {
namespace {

using cellfly::testing::check_xml;

Series series(std::string label, std::vector<double> x, std::vector<double> y, SeriesStyle style = SeriesStyle::Line) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  return s;
}

ChartOptions titled(std::string title, std::string x_label = "", std::string y_label = "") {
  ChartOptions o;
  o.title = std::move(title);
  o.x_label = std::move(x_label);
  o.y_label = std::move(y_label);
  return o;
}

ChartOptions scales(AxisScale x, AxisScale y) {
  ChartOptions o;
  o.x_scale = x;
  o.y_scale = y;
  return o;
}

// Canvas 720 x 480 with a title: plot area x in [78, 696], y in [44, 424].
TEST(LineChart, DataToPixelsByHand) {
  LineChart chart(titled("T", "x", "y"));
  chart.add(series("line", {0.0, 5.0, 10.0}, {0.0, 50.0, 100.0}));
  EXPECT_EQ(chart.plot_left(), 78.0);
  EXPECT_EQ(chart.plot_top(), 44.0);
  EXPECT_EQ(chart.plot_right(), 696.0);
  EXPECT_EQ(chart.plot_bottom(), 424.0);
  EXPECT_DOUBLE_EQ(chart.x_axis().to_px(5.0), 387.0);   // 78 + 618 / 2
  EXPECT_DOUBLE_EQ(chart.y_axis().to_px(50.0), 234.0);  // 424 - 380 / 2
  const std::string svg = chart.svg();
  EXPECT_NE(svg.find("points=\"78.00,424.00 387.00,234.00 696.00,44.00 \""), std::string::npos) << svg;
  const auto xml = check_xml(svg);
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("svg"), 1);
  EXPECT_EQ(xml.count.at("polyline"), 1);
  // 6 x tick labels (0..10 by 2), 6 y tick labels (0..100 by 20), title, 2 axis labels, legend.
  EXPECT_EQ(xml.count.at("text"), 6 + 6 + 1 + 2 + 1);
}

// Ranges as in NiceRange.WidensToRoundValues; the ends are ticks of the axis.
TEST(LineChart, DataRangeIsRounded) {
  LineChart chart(ChartOptions{});
  chart.add(series("", {0.13, 0.87}, {3.0, 47.0}, SeriesStyle::Markers));
  EXPECT_NEAR(chart.x_axis().lo(), 0.0, 1e-12);
  EXPECT_NEAR(chart.x_axis().hi(), 1.0, 1e-12);
  EXPECT_NEAR(chart.y_axis().lo(), 0.0, 1e-12);
  EXPECT_NEAR(chart.y_axis().hi(), 50.0, 1e-12);
  EXPECT_EQ(chart.x_axis().ticks().front().value, 0.0);
  EXPECT_NEAR(chart.x_axis().ticks().back().value, 1.0, 1e-12);
  EXPECT_NEAR(chart.y_axis().ticks().back().value, 50.0, 1e-12);
  const auto xml = check_xml(chart.svg());
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.count("polyline"), 0u);
  EXPECT_EQ(xml.count.at("circle"), 2);
}

TEST(LineChart, ExplicitRangesWin) {
  ChartOptions o;
  o.x_range = std::pair{0.0, 20.0};
  o.y_range = std::pair{-1.0, 1.0};
  LineChart chart(o);
  chart.add(series("", {0.0, 5.0}, {0.0, 0.5}));
  EXPECT_EQ(chart.x_axis().lo(), 0.0);
  EXPECT_EQ(chart.x_axis().hi(), 20.0);
  // No title: plot area y in [20, 424]; 0 is half way.
  EXPECT_DOUBLE_EQ(chart.y_axis().to_px(0.0), 222.0);
}

// Log-log: the point with y = 0 cannot be drawn, so the line breaks into two pieces and the
// point does not widen the x range.
TEST(LineChart, LogLogSkipsNonPositiveValues) {
  LineChart chart(scales(AxisScale::Log, AxisScale::Log));
  chart.add(series("runtime", {1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0}, {1.0, 2.0, 0.0, 3.0, 4.0, 5.0}));
  EXPECT_DOUBLE_EQ(chart.x_axis().lo(), 1.0);
  EXPECT_DOUBLE_EQ(chart.x_axis().hi(), 100000.0);
  EXPECT_DOUBLE_EQ(chart.y_axis().lo(), 1.0);
  EXPECT_DOUBLE_EQ(chart.y_axis().hi(), 10.0);
  EXPECT_NEAR(chart.x_axis().to_px(1000.0), 78.0 + 0.6 * 618.0, 1e-9);
  const auto xml = check_xml(chart.svg());
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("polyline"), 2);
}

TEST(LineChart, NonFiniteValuesBreakTheLine) {
  LineChart chart(ChartOptions{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  chart.add(series("", {0, 1, 2, 3, 4}, {0, 1, nan, 3, 4}));
  const auto xml = check_xml(chart.svg());
  EXPECT_EQ(xml.problem, "");
  EXPECT_EQ(xml.count.at("polyline"), 2);
}

TEST(LineChart, EscapesTextAndMarksPoints) {
  LineChart chart(titled("a < b & \"c\"", "T (s)", "E (kJ)"));
  Series dashed = series("x<y", {1, 2}, {2, 1});
  dashed.dashed = true;
  chart.add(dashed);
  chart.mark({1, 2, "(Tmin, E_Tmin)"});
  chart.mark({2, 1, "(T_Emin, Emin)"});
  const std::string svg = chart.svg();
  const auto xml = check_xml(svg);
  EXPECT_EQ(xml.problem, "");
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(svg.find("x&lt;y"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find("(Tmin, E_Tmin)"), std::string::npos);
  EXPECT_EQ(xml.count.at("circle"), 2);
}

TEST(LineChart, RejectsMismatchedSeries) {
  LineChart chart(ChartOptions{});
  EXPECT_THROW(chart.add(series("", {1, 2}, {1})), std::invalid_argument);
}

TEST(EcdfSeries, StepsThroughSortedValues) {
  const Series s = ecdf_series({3.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0}, "gap");
  EXPECT_EQ(s.label, "gap");
  EXPECT_EQ(s.x, (std::vector<double>{1, 1, 2, 2, 3, 3}));
  ASSERT_EQ(s.y.size(), 6u);
  const std::vector<double> want{0.0, 1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 1.0};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(s.y[i], want[i]);
}

TEST(XmlCheck, CatchesMalformedDocuments) {
  EXPECT_NE(check_xml("<svg><g></svg>").problem, "");
  EXPECT_NE(check_xml("<svg a=1/>").problem, "");
  EXPECT_NE(check_xml("<svg>a & b</svg>").problem, "");
  EXPECT_NE(check_xml("<a/><b/>").problem, "");
  EXPECT_EQ(check_xml("<svg x=\"1\"><g>a &amp; b</g><line/></svg>\n").problem, "");
}

}  // namespace
}  // namespace cellfly::verify
