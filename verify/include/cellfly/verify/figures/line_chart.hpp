#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cellfly/verify/figures/chart_axis.hpp"

namespace cellfly::verify {

enum class SeriesStyle { Line, Markers, LineAndMarkers };

struct Series {
  std::string label;  ///< legend text; empty: not in the legend
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::Line;
  std::string colour;  ///< SVG colour; empty: from the palette, in order
  bool dashed = false;
};

/// A highlighted point with a text label beside it.
struct ChartMark {
  double x = 0.0;
  double y = 0.0;
  std::string text;
  std::string colour = "#222";
  bool label_below = false;  ///< the text under the point instead of above it
};

enum class LegendPosition { TopRight, TopLeft, BottomRight, BottomLeft, None };

struct ChartOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  AxisScale x_scale = AxisScale::Linear;
  AxisScale y_scale = AxisScale::Linear;
  std::optional<std::pair<double, double>> x_range;  ///< default: the data's, made round
  std::optional<std::pair<double, double>> y_range;
  double width = 720.0;
  double height = 480.0;
  LegendPosition legend = LegendPosition::TopRight;
};

/// A line / scatter chart written as standalone SVG: frame, ticks with labels and grid lines,
/// axis labels, title, legend, marked points. Points a log axis cannot show (<= 0) and
/// non-finite values are skipped (a line is broken there).
class LineChart {
 public:
  explicit LineChart(ChartOptions options);

  void add(Series series);
  void mark(ChartMark mark);

  /// The axes the data is drawn on (ranges from the options or the data).
  [[nodiscard]] ChartAxis x_axis() const;
  [[nodiscard]] ChartAxis y_axis() const;
  /// The plot area in pixels: left, top, right, bottom.
  [[nodiscard]] double plot_left() const;
  [[nodiscard]] double plot_top() const;
  [[nodiscard]] double plot_right() const;
  [[nodiscard]] double plot_bottom() const;

  [[nodiscard]] std::string svg() const;

 private:
  [[nodiscard]] std::pair<double, double> data_range(bool x_coordinate) const;
  ChartOptions options_;
  std::vector<Series> series_;
  std::vector<ChartMark> marks_;
};

/// The empirical distribution function of `values` as a step line from (x_min, 0) to
/// (x_max, 1): y is the fraction of values <= x. Non-finite values are dropped (on a log x
/// axis so are zeros: clamp them first if they matter).
Series ecdf_series(std::vector<double> values, std::string label);

}  // namespace cellfly::verify
