// cellfly check SCENARIO TRAJECTORY: is a given path inside the coverage, how long is it, and how
// far from the optimum (docs/cli.md, docs/verification.md).

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/io/plan_svg.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/check_trajectory.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "outage_flags.hpp"
#include "trajectory_file.hpp"

namespace cellfly::cli {

namespace {

struct CheckArgs {
  std::string scenario;
  std::string trajectory;
  std::string json;
  std::string svg;
  OutageFlags outage;
};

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

nlohmann::json to_json(const verify::TrajectoryCheck& c, const core::Scenario& sc, const std::string& trajectory) {
  nlohmann::json doc;
  doc["scenario"] = sc.name;
  doc["trajectory"] = trajectory;
  doc["feasible"] = c.feasible;
  doc["length"] = c.length;
  doc["length_bounds"] = {c.length_bounds[0], c.length_bounds[1]};
  doc["first_uncovered"] = c.first_uncovered ? point(*c.first_uncovered) : nlohmann::json(nullptr);
  nlohmann::json unc = nlohmann::json::array();
  for (const verify::UncoveredStretch& s : c.uncovered) {
    unc.push_back({{"from", point(s.from)}, {"to", point(s.to)}, {"length", s.length},
                   {"max_violation_m", s.max_violation_m}, {"segment", s.first_segment}});
  }
  doc["uncovered"] = unc;
  doc["uncovered_length"] = c.uncovered_length;
  doc["max_violation_m"] = c.max_violation_m;
  doc["min_margin_m"] = c.min_margin_m;
  nlohmann::json legs = nlohmann::json::array();
  for (const verify::ServedLeg& l : c.legs) {
    legs.push_back({{"station", station_id(sc, l.station)}, {"from", point(l.from)}, {"to", point(l.to)}, {"length", l.length}});
  }
  doc["legs"] = legs;
  nlohmann::json hos = nlohmann::json::array();
  for (const verify::HandoverPoint& h : c.handovers) {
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

std::string summary(const verify::TrajectoryCheck& c, const core::Scenario& sc, std::size_t waypoints) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations)   trajectory: "
     << waypoints << " waypoints\n";
  os << "feasible (exact): " << (c.feasible ? "yes" : "no") << "   length: " << c.length << " m (proved in ["
     << std::setprecision(17) << c.length_bounds[0] << ", " << c.length_bounds[1] << "])\n" << std::setprecision(9);
  if (!c.feasible) {
    os << "uncovered: " << c.uncovered.size() << " stretches, " << c.uncovered_length << " m (approximate); first leaves at ("
       << c.first_uncovered->x() << ", " << c.first_uncovered->y() << "); at most " << c.max_violation_m
       << " m from the coverage (proved)\n";
  }
  os << "min margin: " << c.min_margin_m << " m (approximate)   legs: " << c.legs.size() << "   handovers: " << c.handovers.size()
     << "\n";
  if (c.optimum) {
    os << "optimum (global): " << c.optimum->length << " m   gap: ";
    if (c.gap) {
      os << *c.gap << "\n";
    } else {
      os << "- (zero-length optimum)\n";
    }
    if (c.optimum->proved) {
      os << "optimum proved: no path in the coverage is shorter than " << std::setprecision(17) << *c.optimum->lower_bound
         << " m, its path is covered (exact) and at most " << c.optimum->upper_bound << " m long\n"
         << std::setprecision(9);
    } else if (c.optimum->lower_bound) {
      os << "optimum not proved: lower bound " << *c.optimum->lower_bound << " m over all sequences\n";
    } else {
      os << "optimum not proved: " << c.optimum->lower_bound_note << "\n";
    }
  } else {
    os << "optimum: none (" << c.optimum_status << ")\n";
  }
  if (c.sequence_optimum) {
    os << "optimum for the given sequence: " << c.sequence_optimum->length << " m (proved >= " << c.sequence_optimum->lower_bound
       << ")\n";
  }
  if (c.max_speed) os << "duration: " << *c.duration_s << " s   max speed: " << *c.max_speed << " m/s\n";
  os << "wall time: " << std::fixed << std::setprecision(3) << c.wall_time_s * 1e3 << " ms\n";
  return os.str();
}

void run_check(const CheckArgs& a) {
  core::Scenario sc = core::load_scenario(a.scenario);
  a.outage.apply_limits(sc);
  const TrajectoryFile file = load_trajectory(a.trajectory, sc);
  for (const std::string& w : file.warnings) std::cerr << "cellfly: warning: " << w << '\n';
  const verify::PreparedNetwork network(sc);
  const verify::TrajectoryCheck c = verify::check_trajectory(network, sc, file.trajectory);
  for (const std::string& w : c.warnings) std::cerr << "cellfly: warning: " << a.trajectory << ": " << w << '\n';
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << summary(c, sc, file.trajectory.waypoints.size());
  // With outage limits (the scenario's or the flags'): the pieces outside the coverage and
  // whether they meet them.
  const core::PlanResult outages = outage_check(sc, file.trajectory.waypoints);
  if (sc.outage.any()) human << outage_summary(outages);
  if (!a.svg.empty()) {
    core::PlanResult path;
    path.method = "trajectory";
    path.length = c.length;
    path.waypoints = file.trajectory.waypoints;
    for (const verify::HandoverPoint& h : c.handovers) path.handovers.push_back({h.point, h.from, h.to, core::HandoverKind::NonTurning});
    std::ostringstream label;
    label << std::fixed << std::setprecision(1) << "trajectory: " << c.length << " m";
    if (!c.feasible) label << ", " << c.uncovered_length << " m uncovered (magenta)";
    std::vector<core::PlanDrawing> drawings{{&path, label.str(), "#d62728"}};
    core::PlanResult optimum;
    if (c.optimum) {
      optimum.method = "global";
      optimum.length = c.optimum->length;
      optimum.waypoints = c.optimum->waypoints;
      drawings.push_back({&optimum, "", "#1f77b4"});
    }
    std::vector<std::vector<core::Vec2>> highlights;
    for (const verify::UncoveredStretch& s : c.uncovered) highlights.push_back(s.points);
    write_text(a.svg, core::plan_svg(sc, drawings, sc.name, highlights));
  }
  if (!a.json.empty()) {
    nlohmann::json doc = to_json(c, sc, a.trajectory);
    if (sc.outage.any()) {
      const nlohmann::json o = core::plan_to_json(outages, sc);
      for (const char* key : {"outages", "outage_max_duration", "outage_total_duration", "outage_limits", "outage_limits_met"}) {
        doc[key] = o[key];
      }
    }
    write_json(a.json, doc);
  }
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "check a given trajectory: exact coverage, rigorous length, uncovered stretches, serving stations, "
               "and its gap to the exact optimum");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("trajectory", args->trajectory,
                  "trajectory file: JSON {\"waypoints\": [[x, y], ...], \"sequence\": [ids], \"times\": [s]} or CSV "
                  "with a header x,y[,t]")
      ->required();
  cmd->add_option("--json", args->json, "write the check as JSON to FILE, or - for stdout");
  cmd->add_option("--svg", args->svg, "draw the scenario, the trajectory (uncovered stretches highlighted) and the optimum");
  args->outage.add_to(*cmd);
  cmd->callback([args] { run_check(*args); });
}

}  // namespace cellfly::cli
