#include "mission_override.hpp"

#include <cmath>
#include <cstdlib>

#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_limits.hpp"
#include "cli_support.hpp"

namespace cellfly::cli {

namespace {

double parse_number(const std::string& text, const std::string& option, const std::string& value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || std::isspace(static_cast<unsigned char>(text.front())) != 0) {
    throw UsageError(option + " " + value + ": expected two numbers X,Y");
  }
  if (!std::isfinite(x)) throw UsageError(option + " " + value + ": the numbers must be finite");
  return x;
}

core::Vec2 parse_point(const std::string& value, const std::string& option, const core::Scenario& sc) {
  const std::size_t comma = value.find(',');
  if (comma == std::string::npos || value.find(',', comma + 1) != std::string::npos) {
    throw UsageError(option + " " + value + ": expected two numbers X,Y" + (sc.projection ? " (lon,lat)" : ""));
  }
  const core::Vec2 p(parse_number(value.substr(0, comma), option, value),
                     parse_number(value.substr(comma + 1), option, value));
  if (sc.projection) {
    try {
      return core::checked_to_metres(*sc.projection, p, option);
    } catch (const core::ScenarioError& e) {
      throw UsageError(e.what());
    }
  }
  if (std::abs(p.x()) > core::kMaxCoordinate || std::abs(p.y()) > core::kMaxCoordinate) {
    throw UsageError(option + " " + value + ": out of range (|x|, |y| <= 1e9 m)");
  }
  return p;
}

}  // namespace

void MissionOverride::add_to(CLI::App& cmd) {
  cmd.add_option("--start", start,
                 "take off here instead of the scenario's start: X,Y in its coordinates (lon,lat for "
                 "a lon/lat scenario)");
  cmd.add_option("--goal", goal, "land here instead of the scenario's goal: X,Y as --start");
}

void MissionOverride::apply(core::Scenario& sc) const {
  if (!start.empty()) sc.start = parse_point(start, "--start", sc);
  if (!goal.empty()) sc.goal = parse_point(goal, "--goal", sc);
}

}  // namespace cellfly::cli
