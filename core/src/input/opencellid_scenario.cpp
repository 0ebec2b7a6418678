#include "cellfly/core/input/opencellid_scenario.hpp"

#include <charconv>
#include <sstream>

#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace cellfly::core {

namespace {

std::string number_text(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
}

void check_size(const CellNetwork& network, const std::string& source) {
  if (network.sites.empty()) {
    const OpenCellidReport& r = network.report;
    throw ScenarioError(source + ": no station is left: " + std::to_string(r.rows) + " rows read, " +
                        std::to_string(r.malformed) + " malformed, filtered out " + std::to_string(r.filtered_radio) +
                        " by radio, " + std::to_string(r.filtered_mcc) + " by mcc, " + std::to_string(r.filtered_net) +
                        " by net, " + std::to_string(r.filtered_bbox) + " by bbox" +
                        (r.filtered_range > 0 ? ", " + std::to_string(r.filtered_range) + " with range 0" : ""));
  }
  if (network.sites.size() > kMaxStations) {
    throw ScenarioError(source + ": " + std::to_string(network.sites.size()) +
                        " stations, more than a scenario holds (1,000,000): select a region or operator");
  }
}

// The coverage resolved: the budget and its radius, or the radius alone.
struct ResolvedCoverage {
  std::optional<LinkBudget> link;
  double radius = 0.0;
};

ResolvedCoverage resolve(const ImportCoverage& c, const CellNetwork& network) {
  ResolvedCoverage out;
  if (c.range_as_radius) {
    for (const CellSite& s : network.sites) {
      if (s.max_range_m < kMinRadius || s.max_range_m > kMaxRadius) {
        throw ScenarioError("station " + s.id + ": range " + std::to_string(s.max_range_m) +
                            " m is out of range for a radius (1e-3 m <= radius <= 1e9 m)");
      }
    }
    return out;
  }
  if (c.radius) {
    if (!(*c.radius >= kMinRadius && *c.radius <= kMaxRadius)) {
      throw ScenarioError("the radius " + number_text(*c.radius) + " m is out of range (1e-3 m <= radius <= 1e9 m)");
    }
    out.radius = *c.radius;
    return out;
  }
  // The loader's own checks and messages for the link object, on a one-station scenario.
  const nlohmann::json probe = {
      {"link", c.link}, {"stations", {{0.0, 0.0}}}, {"start", {0.0, 0.0}}, {"goal", {0.0, 0.0}}};
  const Scenario sc = parse_scenario(probe.dump(), "the link options");
  out.link = sc.links.at(0);
  out.radius = sc.stations.at(0).radius;
  return out;
}

Vec2 mission_point(const std::optional<Vec2>& given, const CellNetwork& network) {
  return given ? *given : network.sites.front().lonlat;
}

}  // namespace

Scenario cell_network_scenario(const CellNetwork& network, const ImportCoverage& coverage, const ImportMission& mission,
                               const std::string& name, const std::string& source) {
  check_size(network, source);
  const ResolvedCoverage resolved = resolve(coverage, network);
  Scenario sc;
  sc.name = name;
  if (resolved.link) sc.links.push_back(*resolved.link);
  sc.stations.reserve(network.sites.size());
  for (const CellSite& site : network.sites) {
    Station st;
    st.id = site.id;
    st.position = site.lonlat;
    st.radius = coverage.range_as_radius ? static_cast<double>(site.max_range_m) : resolved.radius;
    st.link = resolved.link ? 0 : -1;
    sc.stations.push_back(std::move(st));
  }
  sc.start = mission_point(mission.start, network);
  sc.goal = mission_point(mission.goal, network);
  project_lonlat_scenario(sc, source);
  return sc;
}

std::string cell_network_json(const CellNetwork& network, const ImportCoverage& coverage, const ImportMission& mission,
                              const std::string& name, const std::string& description) {
  check_size(network, name);
  const ResolvedCoverage resolved = resolve(coverage, network);
  std::string out = "{\n  \"name\": " + nlohmann::json(name).dump() +
                    ",\n  \"description\": " + nlohmann::json(description).dump() +
                    ",\n  \"coordinates\": \"lonlat\",\n";
  if (resolved.link) {
    out += "  \"link\": " + coverage.link.dump() + ",\n";
  } else if (!coverage.range_as_radius) {
    out += "  \"radius\": " + number_text(resolved.radius) + ",\n";
  }
  auto point = [](Vec2 p) {
    std::string text = "[";  // not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that
    text += number_text(p.x());
    text += ", ";
    text += number_text(p.y());
    return text + "]";
  };
  out += "  \"start\": " + point(mission_point(mission.start, network)) + ",\n";
  out += "  \"goal\": " + point(mission_point(mission.goal, network)) + ",\n";
  out += "  \"stations\": [\n";
  out.reserve(out.size() + network.sites.size() * 72);
  for (std::size_t i = 0; i < network.sites.size(); ++i) {
    const CellSite& s = network.sites[i];
    // Ids are RADIO-digits: nothing to escape.
    out +=
        "    {\"id\": \"" + s.id + "\", \"x\": " + number_text(s.lonlat.x()) + ", \"y\": " + number_text(s.lonlat.y());
    if (coverage.range_as_radius) out += ", \"radius\": " + std::to_string(s.max_range_m);
    out += i + 1 < network.sites.size() ? "},\n" : "}\n";
  }
  out += "  ]\n}\n";
  return out;
}

}  // namespace cellfly::core
