#include "cellfly/verify/figures/line_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "cellfly/core/io/svg_document.hpp"

namespace cellfly::verify {

namespace {

constexpr std::array<const char*, 8> kPalette{"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                              "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"};
constexpr double kMarginLeft = 78.0;
constexpr double kMarginRight = 24.0;
constexpr double kMarginBottom = 56.0;
constexpr double kCharWidth = 6.6;  // average glyph width of 12 px sans-serif, for box sizes

std::string colour_of(const Series& s, std::size_t index) {
  return s.colour.empty() ? kPalette[index % kPalette.size()] : s.colour;
}

bool draws_line(SeriesStyle s) { return s != SeriesStyle::Markers; }
bool draws_markers(SeriesStyle s) { return s != SeriesStyle::Line; }

}  // namespace

LineChart::LineChart(ChartOptions options) : options_(std::move(options)) {
  if (!(options_.width > kMarginLeft + kMarginRight + 40.0) || !(options_.height > kMarginBottom + 80.0)) {
    throw std::invalid_argument("line chart: the canvas is too small");
  }
}

void LineChart::add(Series series) {
  if (series.x.size() != series.y.size()) throw std::invalid_argument("line chart: x and y differ in length");
  series_.push_back(std::move(series));
}

void LineChart::mark(ChartMark mark) { marks_.push_back(std::move(mark)); }

double LineChart::plot_left() const { return kMarginLeft; }
double LineChart::plot_top() const { return options_.title.empty() ? 20.0 : 44.0; }
double LineChart::plot_right() const { return options_.width - kMarginRight; }
double LineChart::plot_bottom() const { return options_.height - kMarginBottom; }

std::pair<double, double> LineChart::data_range(bool x_coordinate) const {
  const AxisScale scale = x_coordinate ? options_.x_scale : options_.y_scale;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  auto take = [&](double v) {
    if (!std::isfinite(v) || (scale == AxisScale::Log && !(v > 0.0))) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      // A point counts only when both of its coordinates can be drawn.
      const double other = x_coordinate ? s.y[i] : s.x[i];
      const AxisScale other_scale = x_coordinate ? options_.y_scale : options_.x_scale;
      if (!std::isfinite(other) || (other_scale == AxisScale::Log && !(other > 0.0))) continue;
      take(x_coordinate ? s.x[i] : s.y[i]);
    }
  }
  for (const ChartMark& m : marks_) take(x_coordinate ? m.x : m.y);
  if (!(lo <= hi)) return scale == AxisScale::Log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
  return nice_range(scale, lo, hi);
}

ChartAxis LineChart::x_axis() const {
  const auto [lo, hi] = options_.x_range ? *options_.x_range : data_range(true);
  return {options_.x_scale, lo, hi, plot_left(), plot_right()};
}

ChartAxis LineChart::y_axis() const {
  const auto [lo, hi] = options_.y_range ? *options_.y_range : data_range(false);
  return {options_.y_scale, lo, hi, plot_bottom(), plot_top()};
}

std::string LineChart::svg() const {
  using core::xml_escape;
  const ChartAxis xa = x_axis();
  const ChartAxis ya = y_axis();
  const double l = plot_left();
  const double t = plot_top();
  const double r = plot_right();
  const double b = plot_bottom();
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options_.width << "\" height=\"" << options_.height
     << "\" viewBox=\"0 0 " << options_.width << ' ' << options_.height << "\">\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<defs><clipPath id=\"plot-area\"><rect x=\"" << l << "\" y=\"" << t << "\" width=\"" << r - l << "\" height=\""
     << b - t << "\"/></clipPath></defs>\n";
  os << "<g font-family=\"sans-serif\" font-size=\"12\">\n";

  // Grid lines and ticks.
  for (const Tick& k : xa.ticks()) {
    const double px = xa.to_px(k.value);
    if (!k.label.empty()) {
      os << "<line x1=\"" << px << "\" y1=\"" << t << "\" x2=\"" << px << "\" y2=\"" << b
         << "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    }
    os << "<line x1=\"" << px << "\" y1=\"" << b << "\" x2=\"" << px << "\" y2=\"" << b + (k.label.empty() ? 3 : 6)
       << "\" stroke=\"#444\" stroke-width=\"1\"/>\n";
    if (!k.label.empty()) {
      os << "<text x=\"" << px << "\" y=\"" << b + 20 << "\" text-anchor=\"middle\" fill=\"#222\">"
         << xml_escape(k.label) << "</text>\n";
    }
  }
  for (const Tick& k : ya.ticks()) {
    const double py = ya.to_px(k.value);
    if (!k.label.empty()) {
      os << "<line x1=\"" << l << "\" y1=\"" << py << "\" x2=\"" << r << "\" y2=\"" << py
         << "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    }
    os << "<line x1=\"" << l - (k.label.empty() ? 3 : 6) << "\" y1=\"" << py << "\" x2=\"" << l << "\" y2=\"" << py
       << "\" stroke=\"#444\" stroke-width=\"1\"/>\n";
    if (!k.label.empty()) {
      os << "<text x=\"" << l - 9 << "\" y=\"" << py + 4 << "\" text-anchor=\"end\" fill=\"#222\">"
         << xml_escape(k.label) << "</text>\n";
    }
  }
  os << "<rect x=\"" << l << "\" y=\"" << t << "\" width=\"" << r - l << "\" height=\"" << b - t
     << "\" fill=\"none\" stroke=\"#444\" stroke-width=\"1\"/>\n";

  // Labels and title.
  if (!options_.x_label.empty()) {
    os << "<text x=\"" << 0.5 * (l + r) << "\" y=\"" << options_.height - 14
       << "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">" << xml_escape(options_.x_label) << "</text>\n";
  }
  if (!options_.y_label.empty()) {
    const double cy = 0.5 * (t + b);
    os << "<text x=\"18\" y=\"" << cy << "\" transform=\"rotate(-90 18 " << cy
       << ")\" text-anchor=\"middle\" font-size=\"13\" fill=\"#222\">" << xml_escape(options_.y_label) << "</text>\n";
  }
  if (!options_.title.empty()) {
    os << "<text x=\"" << 0.5 * options_.width
       << "\" y=\"26\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\">"
       << xml_escape(options_.title) << "</text>\n";
  }

  // Data, clipped to the plot area.
  os << "<g clip-path=\"url(#plot-area)\">\n";
  for (std::size_t si = 0; si < series_.size(); ++si) {
    const Series& s = series_[si];
    const std::string colour = colour_of(s, si);
    auto drawable = [&](std::size_t i) { return xa.drawable(s.x[i]) && ya.drawable(s.y[i]); };
    if (draws_line(s.style)) {
      const std::string dash = s.dashed ? " stroke-dasharray=\"6 4\"" : "";
      std::size_t i = 0;
      while (i < s.x.size()) {
        while (i < s.x.size() && !drawable(i)) ++i;
        std::ostringstream pts;
        pts << std::fixed << std::setprecision(2);
        std::size_t n = 0;
        for (; i < s.x.size() && drawable(i); ++i, ++n) pts << xa.to_px(s.x[i]) << ',' << ya.to_px(s.y[i]) << ' ';
        if (n >= 2) {
          os << "<polyline points=\"" << pts.str() << "\" fill=\"none\" stroke=\"" << colour
             << "\" stroke-width=\"2\" stroke-linejoin=\"round\"" << dash << "/>\n";
        }
      }
    }
    if (draws_markers(s.style)) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!drawable(i)) continue;
        os << "<circle cx=\"" << xa.to_px(s.x[i]) << "\" cy=\"" << ya.to_px(s.y[i]) << "\" r=\"3\" fill=\"" << colour
           << "\" fill-opacity=\"0.75\"/>\n";
      }
    }
  }
  for (const ChartMark& m : marks_) {
    if (!xa.drawable(m.x) || !ya.drawable(m.y)) continue;
    os << "<circle cx=\"" << xa.to_px(m.x) << "\" cy=\"" << ya.to_px(m.y) << "\" r=\"5\" fill=\"" << m.colour
       << "\" stroke=\"white\" stroke-width=\"1.5\"/>\n";
  }
  os << "</g>\n";
  // Mark labels are not clipped: they may reach into the margin. Right half: text to the left.
  for (const ChartMark& m : marks_) {
    if (m.text.empty() || !xa.drawable(m.x) || !ya.drawable(m.y)) continue;
    const double px = xa.to_px(m.x);
    const bool left = px > 0.5 * (l + r);
    os << "<text x=\"" << px + (left ? -9 : 9) << "\" y=\"" << ya.to_px(m.y) + (m.label_below ? 18 : -8)
       << "\" text-anchor=\"" << (left ? "end" : "start") << "\" fill=\"" << m.colour << "\">" << xml_escape(m.text)
       << "</text>\n";
  }

  // Legend.
  std::vector<std::size_t> listed;
  std::size_t longest = 0;
  for (std::size_t si = 0; si < series_.size(); ++si) {
    if (series_[si].label.empty()) continue;
    listed.push_back(si);
    longest = std::max(longest, series_[si].label.size());
  }
  if (options_.legend != LegendPosition::None && !listed.empty()) {
    const double w = 40.0 + kCharWidth * static_cast<double>(longest) + 10.0;
    const double h = 18.0 * static_cast<double>(listed.size()) + 8.0;
    const bool right = options_.legend == LegendPosition::TopRight || options_.legend == LegendPosition::BottomRight;
    const bool top = options_.legend == LegendPosition::TopRight || options_.legend == LegendPosition::TopLeft;
    const double x0 = right ? r - 10.0 - w : l + 10.0;
    const double y0 = top ? t + 10.0 : b - 10.0 - h;
    os << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << w << "\" height=\"" << h
       << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\" stroke-width=\"1\"/>\n";
    for (std::size_t k = 0; k < listed.size(); ++k) {
      const Series& s = series_[listed[k]];
      const std::string colour = colour_of(s, listed[k]);
      const double cy = y0 + 13.0 + 18.0 * static_cast<double>(k);
      if (draws_line(s.style)) {
        os << "<line x1=\"" << x0 + 8 << "\" y1=\"" << cy << "\" x2=\"" << x0 + 32 << "\" y2=\"" << cy << "\" stroke=\""
           << colour << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
      }
      if (draws_markers(s.style)) {
        os << "<circle cx=\"" << x0 + 20 << "\" cy=\"" << cy << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
      }
      os << "<text x=\"" << x0 + 40 << "\" y=\"" << cy + 4 << "\" fill=\"#222\">" << xml_escape(s.label) << "</text>\n";
    }
  }
  os << "</g>\n</svg>\n";
  return os.str();
}

Series ecdf_series(std::vector<double> values, std::string label) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  std::sort(values.begin(), values.end());
  Series s;
  s.label = std::move(label);
  const auto n = static_cast<double>(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    s.x.push_back(values[i]);
    s.y.push_back(static_cast<double>(i) / n);
    s.x.push_back(values[i]);
    s.y.push_back(static_cast<double>(i + 1) / n);
  }
  return s;
}

}  // namespace cellfly::verify
