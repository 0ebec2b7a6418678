#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cellfly::verify {

enum class AxisScale { Linear, Log };

struct Tick {
  double value = 0.0;
  std::string label;  ///< empty for a minor tick
};

/// A round step (1, 2 or 5 x 10^k) that cuts `span` into about `intervals` pieces.
double nice_step(double span, int intervals = 5);

/// Ticks at the multiples of nice_step(hi - lo) inside [lo, hi], labelled with as many
/// decimals as the step needs.
std::vector<Tick> linear_ticks(double lo, double hi, int intervals = 5);

/// Ticks at the powers of ten inside [lo, hi] (0 < lo < hi), labelled; when fewer than two
/// fall inside, at 1, 2 and 5 x 10^k. Unlabelled minor ticks at 2..9 x 10^k.
std::vector<Tick> log_ticks(double lo, double hi);

/// [lo, hi] widened to round values: the enclosing multiples of the linear step, or the
/// enclosing powers of ten. An empty span is widened around its value.
std::pair<double, double> nice_range(AxisScale scale, double lo, double hi, int intervals = 5);

/// One axis: data values in [lo, hi] mapped onto pixels [px_from, px_to] (px_from is where
/// lo lands, so a y axis has px_from at the bottom), linearly or in log10.
class ChartAxis {
 public:
  ChartAxis(AxisScale scale, double lo, double hi, double px_from, double px_to);

  [[nodiscard]] double to_px(double value) const;
  /// Whether the value can be drawn (a log axis cannot draw values <= 0).
  [[nodiscard]] bool drawable(double value) const;
  [[nodiscard]] std::vector<Tick> ticks() const;
  [[nodiscard]] AxisScale scale() const { return scale_; }
  [[nodiscard]] double lo() const { return lo_; }
  [[nodiscard]] double hi() const { return hi_; }

 private:
  [[nodiscard]] double transform(double value) const;
  AxisScale scale_;
  double lo_;
  double hi_;
  double px_from_;
  double px_to_;
};

}  // namespace cellfly::verify
