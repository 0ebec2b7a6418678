#include "cellfly/core/io/plan_json.hpp"

#include "cellfly/core/geodetic/geodesic.hpp"
#include "cellfly/core/outage_pieces.hpp"

namespace cellfly::core {

nlohmann::json to_json(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json projection_to_json(const GeodeticProjection& projection) {
  return {{"definition", projection.definition()}, {"centre", to_json(projection.centre())}};
}

namespace {

// A lon/lat scenario's plan also in lon/lat: waypoints_lonlat, handovers[].lonlat, and the
// path's length on the WGS84 ellipsoid.
void add_lonlat(nlohmann::json& out, const PlanResult& r, const GeodeticProjection& projection) {
  using nlohmann::json;
  out["coordinates"] = "lonlat";
  out["projection"] = projection_to_json(projection);
  std::vector<Vec2> lonlat;
  json waypoints = json::array();
  for (const Vec2& p : r.waypoints) {
    lonlat.push_back(projection.to_lonlat(p));
    waypoints.push_back(to_json(lonlat.back()));
  }
  out["waypoints_lonlat"] = waypoints;
  for (std::size_t i = 0; i < r.handovers.size(); ++i) {
    out["handovers"][i]["lonlat"] = to_json(projection.to_lonlat(r.handovers[i].point));
  }
  out["geodesic_length"] = r.feasible() ? json(geodesic_length(lonlat)) : json(nullptr);
}

// The outage method's fields (docs/outage.md): every piece outside the coverage and the limits.
void add_outage_json(nlohmann::json& out, const OutageReport& o, bool feasible) {
  using nlohmann::json;
  json pieces = json::array();
  for (const OutagePiece& p : o.pieces) {
    pieces.push_back(
        {{"from", to_json(p.from)}, {"to", to_json(p.to)}, {"length", p.length}, {"duration", p.duration}});
  }
  out["outages"] = pieces;
  out["outage_max_duration"] = feasible ? json(o.max_duration) : json(nullptr);
  out["outage_total_duration"] = feasible ? json(o.total_duration) : json(nullptr);
  out["outage_limits"] = {{"max_duration_s", o.max_limit_s ? json(*o.max_limit_s) : json(nullptr)},
                          {"total_duration_s", o.total_limit_s ? json(*o.total_limit_s) : json(nullptr)}};
  out["outage_limits_met"] = feasible ? json(meets_limits(o)) : json(nullptr);
}

}  // namespace

nlohmann::json radii_to_json(const Scenario& scenario) {
  nlohmann::json out = nlohmann::json::array();
  for (const Station& s : scenario.stations) out.push_back(s.radius);
  return out;
}

nlohmann::json plan_to_json(const PlanResult& r, const Scenario& scenario) {
  using nlohmann::json;
  json out;
  out["scenario"] = scenario.name;
  out["method"] = r.method;
  out["radii"] = radii_to_json(scenario);
  out["feasible"] = r.feasible();
  out["status"] = std::string(to_string(r.status));
  if (!r.feasible()) out["reason"] = std::string(to_string(r.status));
  out["length"] = r.feasible() ? json(r.length) : json(nullptr);
  out["time"] = r.feasible() ? json(r.time) : json(nullptr);
  out["time_at_max_speed"] = r.feasible() ? json(r.length / scenario.uav.max_speed) : json(nullptr);
  out["speed"] = scenario.uav.speed;
  out["sequence"] = r.sequence;
  json ids = json::array();
  for (int b : r.sequence) ids.push_back(scenario.stations[static_cast<std::size_t>(b)].id);
  out["sequence_ids"] = ids;
  json waypoints = json::array();
  for (const Vec2& p : r.waypoints) waypoints.push_back(to_json(p));
  out["waypoints"] = waypoints;
  json handovers = json::array();
  for (const Handover& h : r.handovers) {
    handovers.push_back({{"x", h.point.x()},
                         {"y", h.point.y()},
                         {"from", h.from},
                         {"to", h.to},
                         {"kind", std::string(to_string(h.kind))}});
  }
  out["handovers"] = handovers;
  if (scenario.projection) add_lonlat(out, r, *scenario.projection);
  out["iterations"] = r.stats.iterations;
  out["total_iterations"] = r.stats.total_iterations;
  out["converged"] = r.stats.converged;
  out["sequences_evaluated"] = r.stats.sequences_evaluated;
  out["sequences_pruned"] = r.stats.sequences_pruned;
  out["fallbacks"] = r.stats.fallbacks;
  out["wall_time_s"] = r.stats.wall_time_s;
  if (r.outage) add_outage_json(out, *r.outage, r.feasible());
  return out;
}

}  // namespace cellfly::core
