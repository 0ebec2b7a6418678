#include "outage_flags.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "cellfly/core/outage_pieces.hpp"

namespace cellfly::cli {

namespace {

double outage_seconds(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(x) || x < 0.0) {
    throw UsageError(flag + " must be a number of seconds >= 0, got \"" + text + "\"");
  }
  return x;
}

}  // namespace

void OutageFlags::add_to(CLI::App& cmd) {
  max_ =
      cmd.add_option("--max-outage", max_text_,
                     "SECONDS: each outage (time out of coverage) at most this long (plan: selects --method outage)");
  total_ = cmd.add_option("--total-outage", total_text_,
                          "SECONDS: all outages together at most this long (plan: selects --method outage)");
  method_ = cmd.get_option_no_throw("--method");
}

bool OutageFlags::apply_limits(core::Scenario& scenario) const {
  const bool max_given = max_ != nullptr && max_->count() > 0;
  const bool total_given = total_ != nullptr && total_->count() > 0;
  if (max_given) scenario.outage.max_duration_s = outage_seconds("--max-outage", max_text_);
  if (total_given) scenario.outage.total_duration_s = outage_seconds("--total-outage", total_text_);
  return max_given || total_given;
}

core::PlanResult outage_check(const core::Scenario& scenario, const std::vector<core::Vec2>& waypoints) {
  core::PlanResult r;
  r.status = core::PlanStatus::Planned;
  r.waypoints = waypoints;
  r.outage = core::outage_report(scenario.disks(), waypoints, scenario.uav.speed, scenario.outage);
  return r;
}

void OutageFlags::apply(core::Scenario& scenario, PlanOptionSet& plan) const {
  const bool flags_given = apply_limits(scenario);
  if (method_ != nullptr && method_->count() > 0) {
    if (flags_given && plan.method != "outage" && plan.method != "outage-dp" && plan.method != "paper") {
      throw UsageError((max_ != nullptr && max_->count() > 0 ? "--max-outage" : "--total-outage") +
                       std::string(" needs --method outage, outage-dp or paper, got --method ") + plan.method);
    }
    return;
  }
  if (scenario.outage.any()) plan.method = "outage";
}

std::string outage_summary(const core::PlanResult& r) {
  if (!r.outage) return {};
  const core::OutageReport& o = *r.outage;
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  auto limit = [](const std::optional<double>& s) {
    std::ostringstream l;
    if (s) {
      l << std::setprecision(3) << *s << " s";
    } else {
      l << "none";
    }
    return l.str();
  };
  os << "outage limits: max " << limit(o.max_limit_s) << ", total " << limit(o.total_limit_s) << '\n';
  if (!r.feasible()) return os.str();
  os << "outages: " << o.pieces.size() << "   longest: " << std::setprecision(3) << o.max_duration
     << " s   total: " << o.total_duration << " s   limits " << (core::meets_limits(o) ? "met" : "NOT met") << '\n';
  for (std::size_t i = 0; i < o.pieces.size(); ++i) {
    const core::OutagePiece& p = o.pieces[i];
    os << std::setprecision(1) << "  outage " << i + 1 << ": (" << p.from.x() << ", " << p.from.y() << ") -> ("
       << p.to.x() << ", " << p.to.y() << ")   " << p.length << " m   " << std::setprecision(3) << p.duration << " s\n";
  }
  return os.str();
}

}  // namespace cellfly::cli
