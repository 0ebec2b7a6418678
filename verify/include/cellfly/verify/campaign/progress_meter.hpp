#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace cellfly::verify {

struct ProgressSnapshot {
  std::size_t done = 0;     ///< pairs completed, including those of earlier runs
  std::size_t total = 0;    ///< pairs in the campaign (or shard)
  std::size_t resumed = 0;  ///< pairs already done when this run started (not in the rate)
  double elapsed_s = 0.0;   ///< since this run started
};

/// "12s", "3:07", "1:05:09".
std::string format_duration(double seconds);
/// "37/120 (30.8%)  2.50/s  elapsed 0:14  ETA 0:33"; the rate counts this run's pairs only.
std::string progress_text(const ProgressSnapshot& s);
/// "[########------------] " + progress_text, the bar `width` characters wide.
std::string progress_bar(const ProgressSnapshot& s, int width = 30);

/// Draws progress on `out`: on a terminal one redrawn bar (at most 10 times a second),
/// otherwise a plain line every `interval_s` seconds. finish() ends with a final line.
class ProgressMeter {
 public:
  ProgressMeter(std::ostream& out, bool terminal, double interval_s = 10.0);
  void update(const ProgressSnapshot& s);
  void finish(const ProgressSnapshot& s);
  /// A message between updates (clears the bar first on a terminal).
  void note(const std::string& line);

 private:
  std::ostream& out_;
  bool terminal_;
  double interval_s_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace cellfly::verify
