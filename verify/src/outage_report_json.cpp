#include "cellfly/verify/outage_report_json.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/scenario_links.hpp"

namespace cellfly::verify {

namespace {

using nlohmann::json;

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json solver_length(const OutageVerification& v, std::string_view prefix) {
  for (const SequenceSolution& s : v.solutions) {
    if (s.solver.rfind(prefix, 0) == 0) return s.length;
  }
  return nullptr;
}

}  // namespace

json outage_verification_to_json(const OutageVerification& v, const core::PlanResult& plan,
                                 const core::Scenario& scenario, const VerifyOptions& options) {
  json out;
  out["scenario"] = scenario.name;
  out["feasible"] = plan.feasible();
  out["planner_length"] = plan.feasible() ? json(plan.length) : json(nullptr);
  out["method"] = plan.method;
  out["verdict"] = v.verdict;
  out["global_lower_bound"] = finite_or_null(v.global_lower_bound);
  out["optimal_over_all_sequences"] = v.optimal_over_all_sequences;
  out["plan"] = core::plan_to_json(plan, scenario);
  out["radii"] = core::radii_to_json(scenario);
  // The plan writer's outage fields, for the pieces measured here.
  core::PlanResult measured = plan;
  if (plan.feasible()) measured.outage = v.outages;
  const json fields = core::plan_to_json(measured, scenario);
  for (const char* key :
       {"outages", "outage_max_duration", "outage_total_duration", "outage_limits", "outage_limits_met"}) {
    out[key] = fields.contains(key) ? fields[key] : json(nullptr);
  }
  out["outage_pieces_within_max"] = v.piece_within_max;
  json sequences = json::array();
  if (plan.feasible()) {
    json s;
    s["sequence"] = v.sequence;
    s["planner_length"] = v.planner_length;
    s["exact_length"] = v.optimum;
    s["ipopt_length"] = solver_length(v, "ipopt");
    s["nlopt_length"] = solver_length(v, "nlopt");
    json solvers = json::array();
    for (const SequenceSolution& sol : v.solutions) {
      solvers.push_back({{"solver", sol.solver},
                         {"success", sol.success},
                         {"status", sol.status},
                         {"length", sol.length},
                         {"feasible", sol.feasible},
                         {"iterations", sol.iterations},
                         {"formulation", sol.formulation},
                         {"wall_time_s", sol.wall_time_s}});
    }
    s["solvers"] = solvers;
    s["solver_spread"] = v.solver_spread;
    s["lower_bound"] = finite_or_null(v.lower_bound);
    s["upper_bound"] = v.upper_bound;
    s["certified_gap"] = finite_or_null(v.certified_gap);
    s["relative_gap"] = finite_or_null(v.relative_gap);
    s["rigorous"] = {{"lower_bound", finite_or_null(v.lower_bound)},
                     {"upper_bound", v.upper_bound},
                     {"certified_gap", finite_or_null(v.certified_gap)},
                     {"relative_gap", finite_or_null(v.relative_gap)},
                     {"optimality_tolerance", options.optimality_tolerance}};
    s["exact"] = {{"endpoints", v.endpoints}, {"outage_pieces", v.outages.pieces.size()}};
    s["checks"] = {{"limits_met", v.limits_met},
                   {"limit_slack_s", 1e-9},
                   {"solver_spread", v.solver_spread},
                   {"solvers_agree", v.solvers_agree},
                   {"agreement_tolerance", options.agreement_tolerance}};
    s["verdict"] = v.verdict;
    sequences.push_back(s);
  }
  out["sequences"] = sequences;
  return out;
}

std::string outage_verification_table(const OutageVerification& v, const core::PlanResult& plan,
                                      const core::Scenario& scenario, const VerifyOptions& options) {
  std::ostringstream os;
  os << "scenario: " << scenario.name << " (" << scenario.stations.size() << " stations, "
     << core::radius_text(scenario) << "), method " << plan.method << "\n";
  if (!plan.feasible()) {
    os << "infeasible (" << core::to_string(plan.status) << "): nothing to verify\n";
    return os.str();
  }
  os << std::fixed << std::setprecision(3);
  os << "path length " << v.planner_length << " m; verdict: " << v.verdict << "\n";
  os << "sequence [";
  for (std::size_t i = 0; i < v.sequence.size(); ++i) os << (i ? " " : "") << scenario.stations[v.sequence[i]].id;
  os << "]\n";
  for (const SequenceSolution& s : v.solutions) {
    os << "  " << std::left << std::setw(16) << s.solver << std::right << std::setw(14) << s.length << " m   "
       << s.status << (s.success ? "" : " (failed)") << "\n";
  }
  std::ostringstream gap;
  gap << std::scientific << std::setprecision(2) << v.certified_gap;
  os << "rigorous: lower bound " << v.lower_bound << " m <= optimum for the sequence <= upper bound " << v.upper_bound
     << " m (gap " << gap.str() << " m)\n";
  if (std::isfinite(v.global_lower_bound)) {
    os << "over all sequences: rigorous lower bound " << v.global_lower_bound << " m; "
       << (v.optimal_over_all_sequences ? "optimal over all sequences, proved"
                                        : "optimality over all sequences not proved")
       << "\n";
  }
  os << "exact: " << v.outages.pieces.size() << " outage piece(s) measured against the union";
  for (std::size_t i = 0; i < v.outages.pieces.size(); ++i) {
    os << (i ? "," : ":") << " " << i + 1 << " " << v.outages.pieces[i].duration << " s"
       << (v.piece_within_max[i] ? "" : " (over the max)");
  }
  os << "\nchecks: limits " << (v.limits_met ? "met" : "NOT met") << " (slack 1e-9 s); solvers "
     << (v.solvers_agree ? "agree" : "DISAGREE") << " (spread " << std::scientific << std::setprecision(1)
     << v.solver_spread << ", tolerance " << options.agreement_tolerance << " relative)\n";
  os << std::defaultfloat << "optimal-for-sequence iff the path starts and ends right, meets the limits and gap <= "
     << options.optimality_tolerance << " x upper bound\n";
  return os.str();
}

}  // namespace cellfly::verify
