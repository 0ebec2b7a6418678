#include "cellfly/verify/figures/chart_axis.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace cellfly::verify {

namespace {

constexpr double kSnap = 1e-9;  // relative slack for values that should sit on a tick

std::string fixed_label(double v, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

std::string general_label(double v) {
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

std::string decade_label(int k) {
  if (k >= 0 && k <= 5) return fixed_label(std::pow(10.0, k), 0);
  if (k < 0 && k >= -4) return fixed_label(std::pow(10.0, k), -k);
  std::ostringstream os;
  os << "1e" << k;
  return os.str();
}

}  // namespace

double nice_step(double span, int intervals) {
  if (!(span > 0.0) || !std::isfinite(span)) throw std::invalid_argument("nice_step: the span must be positive");
  const double raw = span / std::max(intervals, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double factor = normalised < 1.5 ? 1.0 : normalised < 3.0 ? 2.0 : normalised < 7.0 ? 5.0 : 10.0;
  return factor * magnitude;
}

std::vector<Tick> linear_ticks(double lo, double hi, int intervals) {
  if (!(hi > lo)) throw std::invalid_argument("linear_ticks: need lo < hi");
  const double step = nice_step(hi - lo, intervals);
  const auto first = static_cast<long long>(std::ceil(lo / step - kSnap));
  const auto last = static_cast<long long>(std::floor(hi / step + kSnap));
  const bool general = std::max(std::abs(lo), std::abs(hi)) >= 1e6 || step < 1e-5;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + kSnap)));
  std::vector<Tick> ticks;
  for (long long i = first; i <= last; ++i) {
    const double v = i == 0 ? 0.0 : static_cast<double>(i) * step;
    ticks.push_back({v, general ? general_label(v) : fixed_label(v, decimals)});
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi) {
  if (!(lo > 0.0 && hi > lo)) throw std::invalid_argument("log_ticks: need 0 < lo < hi");
  const auto k_lo = static_cast<int>(std::floor(std::log10(lo) + kSnap));
  const auto k_hi = static_cast<int>(std::floor(std::log10(hi) + kSnap));
  auto inside = [&](double v) { return v >= lo * (1.0 - kSnap) && v <= hi * (1.0 + kSnap); };
  std::vector<Tick> labelled;
  for (int k = k_lo; k <= k_hi; ++k) {
    if (inside(std::pow(10.0, k))) labelled.push_back({std::pow(10.0, k), decade_label(k)});
  }
  const bool sparse = labelled.size() < 2;
  if (sparse) {
    labelled.clear();
    for (int k = k_lo; k <= k_hi; ++k) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, k);
        if (inside(v)) labelled.push_back({v, general_label(v)});
      }
    }
  }
  std::vector<Tick> ticks = labelled;
  for (int k = k_lo; k <= k_hi; ++k) {
    for (int m = 2; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k);
      if (sparse && (m == 2 || m == 5)) continue;
      if (inside(v)) ticks.push_back({v, ""});
    }
  }
  std::sort(ticks.begin(), ticks.end(), [](const Tick& a, const Tick& b) { return a.value < b.value; });
  return ticks;
}

std::pair<double, double> nice_range(AxisScale scale, double lo, double hi, int intervals) {
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("nice_range: bad range");
  if (scale == AxisScale::Log) {
    if (!(lo > 0.0)) throw std::invalid_argument("nice_range: a log axis needs positive values");
    double a = std::pow(10.0, std::floor(std::log10(lo) + kSnap));
    double b = std::pow(10.0, std::ceil(std::log10(hi) - kSnap));
    if (b <= a) {
      a /= 10.0;
      b *= 10.0;
    }
    return {a, b};
  }
  if (hi - lo <= kSnap * std::max(std::abs(lo), std::abs(hi))) {
    const double pad = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  // Widen to the step's multiples, then again with the step of the widened span, so that the
  // ends are ticks of the final axis (linear_ticks recomputes the step from the range).
  double a = lo;
  double b = hi;
  for (int round = 0; round < 4; ++round) {
    const double step = nice_step(b - a, intervals);
    const double na = std::floor(lo / step + kSnap) * step;
    const double nb = std::ceil(hi / step - kSnap) * step;
    if (na == a && nb == b) break;
    a = na;
    b = nb;
  }
  return {a, b};
}

ChartAxis::ChartAxis(AxisScale scale, double lo, double hi, double px_from, double px_to)
    : scale_(scale), lo_(lo), hi_(hi), px_from_(px_from), px_to_(px_to) {
  if (!(hi > lo)) throw std::invalid_argument("chart axis: need lo < hi");
  if (scale == AxisScale::Log && !(lo > 0.0)) throw std::invalid_argument("chart axis: a log axis needs lo > 0");
}

double ChartAxis::transform(double v) const { return scale_ == AxisScale::Log ? std::log10(v) : v; }

double ChartAxis::to_px(double v) const {
  const double f = (transform(v) - transform(lo_)) / (transform(hi_) - transform(lo_));
  return px_from_ + f * (px_to_ - px_from_);
}

bool ChartAxis::drawable(double v) const { return std::isfinite(v) && (scale_ == AxisScale::Linear || v > 0.0); }

std::vector<Tick> ChartAxis::ticks() const {
  return scale_ == AxisScale::Log ? log_ticks(lo_, hi_) : linear_ticks(lo_, hi_);
}

}  // namespace cellfly::verify
