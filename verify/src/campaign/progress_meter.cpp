#include "cellfly/verify/campaign/progress_meter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace cellfly::verify {

std::string format_duration(double seconds) {
  const auto total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  const long long h = total / 3600;
  const long long m = (total / 60) % 60;
  const long long s = total % 60;
  char buf[48];
  if (total < 60) {
    std::snprintf(buf, sizeof buf, "%llds", s);
  } else if (h == 0) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", m, s);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", h, m, s);
  }
  return buf;
}

std::string progress_text(const ProgressSnapshot& s) {
  std::ostringstream os;
  const double fraction = s.total == 0 ? 1.0 : static_cast<double>(s.done) / static_cast<double>(s.total);
  const double fresh = static_cast<double>(s.done - std::min(s.resumed, s.done));
  const double rate = s.elapsed_s > 0.0 ? fresh / s.elapsed_s : 0.0;
  os << s.done << '/' << s.total << " (" << std::fixed << std::setprecision(1) << 100.0 * fraction << "%)  ";
  os << std::setprecision(2) << rate << "/s  elapsed " << format_duration(s.elapsed_s) << "  ETA ";
  if (s.done >= s.total) {
    os << "0s";
  } else if (rate > 0.0) {
    os << format_duration(static_cast<double>(s.total - s.done) / rate);
  } else {
    os << '?';
  }
  return os.str();
}

std::string progress_bar(const ProgressSnapshot& s, int width) {
  const double fraction = s.total == 0 ? 1.0 : static_cast<double>(s.done) / static_cast<double>(s.total);
  const auto filled = static_cast<int>(std::floor(fraction * width));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '-') + "] " + progress_text(s);
}

ProgressMeter::ProgressMeter(std::ostream& out, bool terminal, double interval_s)
    : out_(out), terminal_(terminal), interval_s_(interval_s) {}

void ProgressMeter::update(const ProgressSnapshot& s) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (drawn_ && since < (terminal_ ? 0.1 : interval_s_)) return;
  last_ = now;
  if (terminal_) {
    out_ << '\r' << progress_bar(s) << "\x1b[K" << std::flush;
  } else if (drawn_) {
    out_ << "progress: " << progress_text(s) << '\n' << std::flush;
  }
  drawn_ = true;
}

void ProgressMeter::finish(const ProgressSnapshot& s) {
  if (terminal_) {
    out_ << '\r' << progress_bar(s) << "\x1b[K\n" << std::flush;
  } else {
    out_ << "progress: " << progress_text(s) << '\n' << std::flush;
  }
  drawn_ = false;
}

void ProgressMeter::note(const std::string& line) {
  if (terminal_ && drawn_) out_ << "\r\x1b[K";
  out_ << line << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace cellfly::verify
