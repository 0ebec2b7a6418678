// Any bytes into core::parse_scenario: the only way out other than a Scenario is a
// ScenarioError (anything else, a crash, a sanitizer report or a hang is a finding). An
// accepted scenario satisfies the loader's documented limits and survives a JSON round trip.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <set>
#include <string_view>

#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace {

using namespace cellfly::core;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_scenario_loader: %s\n", what);
  std::abort();
}

bool finite_point(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinate &&
         std::abs(p.y()) <= kMaxCoordinate;
}

void check(const Scenario& sc) {
  if (sc.stations.empty() || sc.stations.size() > kMaxStations) fail("station count outside the limits");
  std::set<std::string> ids;
  for (const Station& s : sc.stations) {
    if (!finite_point(s.position)) fail("station position outside the limits");
    if (!(s.radius >= kMinRadius && s.radius <= kMaxRadius)) fail("radius outside the limits");
    if (s.id.empty() || !ids.insert(s.id).second) fail("empty or duplicate id accepted");
  }
  if (!finite_point(sc.start) || !finite_point(sc.goal)) fail("start or goal outside the limits");
  if (!(sc.uav.speed > 0.0 && sc.uav.speed <= sc.uav.max_speed && std::isfinite(sc.uav.max_speed))) {
    fail("bad speeds accepted");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scenario sc;
  try {
    sc = parse_scenario(text, "fuzz");
  } catch (const ScenarioError& e) {
    const std::string_view what = e.what();
    if (what.empty() || what.find('\n') != std::string_view::npos) fail("message not one line");
    return 0;
  }
  check(sc);
  // What the loader accepted, written back and read again, is the same scenario: bit for bit
  // in planar metres; a lon/lat scenario is written back in degrees and projected again, which
  // rounds, so there its points agree to a micrometre.
  const Scenario again = parse_scenario(scenario_to_json(sc), "round trip");
  const double tolerance = sc.projection ? 1e-6 : 0.0;
  const auto same = [tolerance](const cellfly::core::Vec2& a, const cellfly::core::Vec2& b) {
    return tolerance == 0.0 ? a == b : (a - b).norm() <= tolerance;
  };
  if (again.stations.size() != sc.stations.size()) fail("round trip changed the station count");
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    const Station& a = sc.stations[i];
    const Station& b = again.stations[i];
    if (a.id != b.id || !same(a.position, b.position) || a.radius != b.radius) fail("round trip changed a station");
  }
  if (!same(again.start, sc.start) || !same(again.goal, sc.goal) || again.name != sc.name) {
    fail("round trip changed the ends");
  }
  return 0;
}
