#include "cellfly/verify/check_json.hpp"

#include <optional>
#include <vector>

#include "cellfly/core/io/plan_json.hpp"

namespace cellfly::verify {

namespace {

nlohmann::json point(const core::Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }
nlohmann::json points(const std::vector<core::Vec2>& ps) {
  nlohmann::json a = nlohmann::json::array();
  for (const core::Vec2& p : ps) a.push_back(point(p));
  return a;
}
nlohmann::json station_id(const core::Scenario& sc, int k) {
  return k < 0 ? nlohmann::json(nullptr) : nlohmann::json(sc.stations[static_cast<std::size_t>(k)].id);
}
nlohmann::json ids(const core::Scenario& sc, const std::vector<int>& seq) {
  nlohmann::json a = nlohmann::json::array();
  for (int k : seq) a.push_back(station_id(sc, k));
  return a;
}
template <class T>
nlohmann::json optional(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json check_to_json(const TrajectoryCheck& c, const core::Scenario& sc, const std::string& trajectory) {
  nlohmann::json doc;
  doc["scenario"] = sc.name;
  doc["radii"] = core::radii_to_json(sc);
  doc["trajectory"] = trajectory;
  doc["feasible"] = c.feasible;
  doc["length"] = c.length;
  doc["length_bounds"] = {c.length_bounds[0], c.length_bounds[1]};
  doc["first_uncovered"] = c.first_uncovered ? point(*c.first_uncovered) : nlohmann::json(nullptr);
  nlohmann::json unc = nlohmann::json::array();
  for (const UncoveredStretch& s : c.uncovered) {
    unc.push_back({{"from", point(s.from)},
                   {"to", point(s.to)},
                   {"length", s.length},
                   {"max_violation_m", s.max_violation_m},
                   {"segment", s.first_segment}});
  }
  doc["uncovered"] = unc;
  doc["uncovered_length"] = c.uncovered_length;
  doc["max_violation_m"] = c.max_violation_m;
  doc["min_margin_m"] = c.min_margin_m;
  nlohmann::json legs = nlohmann::json::array();
  for (const ServedLeg& l : c.legs) {
    legs.push_back(
        {{"station", station_id(sc, l.station)}, {"from", point(l.from)}, {"to", point(l.to)}, {"length", l.length}});
  }
  doc["legs"] = legs;
  nlohmann::json hos = nlohmann::json::array();
  for (const HandoverPoint& h : c.handovers) {
    hos.push_back({{"point", point(h.point)}, {"from", station_id(sc, h.from)}, {"to", station_id(sc, h.to)}});
  }
  doc["handovers"] = hos;
  if (c.optimum) {
    doc["optimum"] = {{"method", "global"},
                      {"length", c.optimum->length},
                      {"lower_bound", optional(c.optimum->lower_bound)},
                      {"lower_bound_note", c.optimum->lower_bound_note},
                      {"upper_bound", c.optimum->upper_bound},
                      {"feasible", c.optimum->feasible},
                      {"proved", c.optimum->proved},
                      {"sequence", ids(sc, c.optimum->sequence)},
                      {"waypoints", points(c.optimum->waypoints)}};
  } else {
    doc["optimum"] = nullptr;
  }
  doc["optimum_status"] = c.optimum_status;
  doc["gap"] = optional(c.gap);
  if (c.sequence_optimum) {
    doc["sequence_optimum"] = {{"length", c.sequence_optimum->length},
                               {"lower_bound", c.sequence_optimum->lower_bound},
                               {"upper_bound", c.sequence_optimum->upper_bound},
                               {"certified", c.sequence_optimum->certified},
                               {"points", points(c.sequence_optimum->points)}};
  } else {
    doc["sequence_optimum"] = nullptr;
  }
  doc["duration_s"] = optional(c.duration_s);
  doc["max_speed"] = optional(c.max_speed);
  doc["warnings"] = c.warnings;
  doc["wall_time_s"] = c.wall_time_s;
  return doc;
}

}  // namespace cellfly::verify
