#include "cellfly/verify/report_json.hpp"

#include <iomanip>
#include <sstream>

#include "cellfly/core/io/plan_json.hpp"

namespace cellfly::verify {

namespace {

using nlohmann::json;

std::string verdict_word(const geometry::CategoryVerdict& v) { return v.pass ? "pass" : "fail"; }

json certificate_json(const geometry::PathCertificate& c) {
  json out{{"handover_regions", verdict_word(c.handover_regions)},
           {"inside", verdict_word(c.inside)},
           {"proposition1", verdict_word(c.proposition1)},
           {"kkt", verdict_word(c.kkt)},
           {"endpoints", c.endpoints ? "pass" : "fail"}};
  json details = json::array();
  std::istringstream lines(geometry::describe_failures(c));
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) details.push_back(line);
  }
  out["details"] = details;
  return out;
}

const SequenceSolution* find_solver(const SequenceVerification& v, std::string_view prefix) {
  for (const SequenceSolution& s : v.solutions) {
    if (s.solver.rfind(prefix, 0) == 0) return &s;
  }
  return nullptr;
}

json length_or_null(const SequenceSolution* s) { return s ? json(s->length) : json(nullptr); }

}  // namespace

json report_to_json(const VerificationReport& report, const core::Scenario& scenario) {
  json out;
  out["scenario"] = scenario.name;
  out["feasible"] = report.plan.feasible();
  out["planner_length"] = report.plan.feasible() ? json(report.plan.length) : json(nullptr);
  out["verdict"] = report.verdict;
  out["plan"] = core::plan_to_json(report.plan, scenario);
  json sequences = json::array();
  for (const SequenceVerification& v : report.sequences) {
    json s;
    s["sequence"] = v.sequence;
    s["planner_length"] = v.planner_length;
    s["planner_iterations"] = v.planner_iterations;
    s["planner_converged"] = v.planner_converged;
    const SequenceSolution* ipopt = find_solver(v, "ipopt");
    const SequenceSolution* nlopt = find_solver(v, "nlopt");
    s["ipopt_length"] = length_or_null(ipopt);
    s["ipopt_status"] = ipopt ? json(ipopt->status) : json(nullptr);
    s["nlopt_length"] = length_or_null(nlopt);
    s["exact_length"] = v.optimum;
    json solvers = json::array();
    for (const SequenceSolution& sol : v.solutions) {
      solvers.push_back({{"solver", sol.solver},
                         {"success", sol.success},
                         {"status", sol.status},
                         {"length", sol.length},
                         {"iterations", sol.iterations},
                         {"kkt_error", sol.kkt_error},
                         {"wall_time_s", sol.wall_time_s}});
    }
    s["solvers"] = solvers;
    s["solver_spread"] = v.solver_spread;
    s["lower_bound"] = v.lower_bound;
    s["certified_gap"] = v.certified_gap;
    s["relative_gap"] = v.relative_gap;
    s["certificates"] = certificate_json(v.planner_certificate);
    s["optimum_certificates"] = certificate_json(v.optimum_certificate);
    s["verdict"] = std::string(to_string(v.verdict));
    sequences.push_back(s);
  }
  out["sequences"] = sequences;
  out["wall_time_s"] = report.wall_time_s;
  return out;
}

std::string report_table(const VerificationReport& report, const core::Scenario& scenario) {
  std::ostringstream os;
  os << "scenario: " << scenario.name << " (" << scenario.stations.size() << " stations)\n";
  if (!report.plan.feasible()) {
    os << "infeasible (" << core::to_string(report.plan.status) << "): nothing to verify\n";
    return os.str();
  }
  os << std::fixed << std::setprecision(3);
  os << "planner length " << report.plan.length << " m; verdict: " << report.verdict << "\n\n";
  os << std::left << std::setw(4) << "#" << std::setw(14) << "planner" << std::setw(14) << "optimum"
     << std::setw(14) << "lower bound" << std::setw(12) << "gap (m)" << std::setw(10) << "spread"
     << std::setw(22) << "certificates" << "verdict\n";
  for (std::size_t i = 0; i < report.sequences.size(); ++i) {
    const SequenceVerification& v = report.sequences[i];
    const geometry::PathCertificate& c = v.planner_certificate;
    std::string certs = std::string(c.handover_regions.pass ? "R" : "r") + (c.inside.pass ? "I" : "i") +
                        (c.proposition1.pass ? "P" : "p") + (c.kkt.pass ? "K" : "k");
    certs += c.pass() ? " (all pass)" : " (failures)";
    std::ostringstream spread;
    spread << std::scientific << std::setprecision(1) << v.solver_spread;
    os << std::setw(4) << i << std::setw(14) << v.planner_length << std::setw(14) << v.optimum << std::setw(14)
       << v.lower_bound << std::setw(12) << v.certified_gap << std::setw(10) << spread.str() << std::setw(22) << certs
       << to_string(v.verdict) << "\n";
  }
  os << "\ncertificates: R handover regions, I inside, P Proposition 1, K KKT (lower case: failed)\n";
  return os.str();
}

}  // namespace cellfly::verify
