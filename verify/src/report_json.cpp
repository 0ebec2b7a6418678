#include "cellfly/verify/report_json.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/scenario_links.hpp"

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

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json points_json(const std::vector<Vec2>& points) {
  json out = json::array();
  for (const Vec2& p : points) out.push_back({p.x(), p.y()});
  return out;
}

}  // namespace

json report_to_json(const VerificationReport& report, const core::Scenario& scenario, const VerifyOptions& options) {
  const geometry::CertificateTolerance& tolerance = options.certificate_tolerance;
  json out;
  out["scenario"] = scenario.name;
  out["feasible"] = report.plan.feasible();
  out["planner_length"] = report.plan.feasible() ? json(report.plan.length) : json(nullptr);
  out["method"] = report.method;
  out["verdict"] = report.verdict;
  out["global_lower_bound"] = number_or_null(report.global_lower_bound);
  out["optimal_over_all_sequences"] = report.optimal_over_all_sequences;
  out["plan"] = core::plan_to_json(report.plan, scenario);
  out["radii"] = core::radii_to_json(scenario);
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
    // rigorous: directed rounding
    s["dual"] = points_json(v.dual);
    s["lower_bound"] = number_or_null(v.lower_bound);
    s["upper_bound"] = v.upper_bound;
    s["certified_gap"] = number_or_null(v.certified_gap);
    s["relative_gap"] = number_or_null(v.relative_gap);
    // exact: decided on the doubles, no tolerance (the violation bound is rigorous)
    s["feasible"] = v.feasible;
    s["max_violation_m"] = v.max_violation_m;
    s["exact"] = {{"feasible", v.feasible},
                  {"endpoints", v.planner_certificate.endpoints ? "pass" : "fail"},
                  {"max_violation_m", v.max_violation_m}};
    s["rigorous"] = {{"lower_bound", number_or_null(v.lower_bound)},
                     {"upper_bound", v.upper_bound},
                     {"certified_gap", number_or_null(v.certified_gap)},
                     {"relative_gap", number_or_null(v.relative_gap)},
                     {"optimality_tolerance", options.optimality_tolerance}};
    // numerical checks with their tolerances: never part of the verdict
    s["checks"] = {{"within_tolerance", v.within_tolerance},
                   {"handover_regions", verdict_word(v.planner_certificate.handover_regions)},
                   {"inside", verdict_word(v.planner_certificate.inside)},
                   {"proposition1", verdict_word(v.planner_certificate.proposition1)},
                   {"proposition1_locates_bend", verdict_word(v.planner_certificate.proposition1_bend)},
                   {"kkt", verdict_word(v.planner_certificate.kkt)},
                   {"position_tolerance", {{"relative", tolerance.relative}, {"absolute_m", tolerance.absolute}}},
                   {"direction_tolerance", tolerance.direction},
                   {"solver_spread", v.solver_spread},
                   {"solvers_agree", v.solvers_agree},
                   {"agreement_tolerance", options.agreement_tolerance}};
    s["certificates"] = certificate_json(v.planner_certificate);
    s["optimum_certificates"] = certificate_json(v.optimum_certificate);
    s["verdict"] = std::string(to_string(v.verdict));
    sequences.push_back(s);
  }
  out["sequences"] = sequences;
  out["wall_time_s"] = report.wall_time_s;
  return out;
}

std::string report_table(const VerificationReport& report, const core::Scenario& scenario,
                         const VerifyOptions& options) {
  std::ostringstream os;
  os << "scenario: " << scenario.name << " (" << scenario.stations.size() << " stations, "
     << core::radius_text(scenario) << "), method " << report.method << "\n";
  if (!report.plan.feasible()) {
    os << "infeasible (" << core::to_string(report.plan.status) << "): nothing to verify\n";
    return os.str();
  }
  os << std::fixed << std::setprecision(3);
  os << "path length " << report.plan.length << " m; verdict: " << report.verdict << "\n\n";
  os << std::left << std::setw(4) << "#" << std::setw(11) << "| exact" << std::setw(44)
     << "| rigorous (directed rounding)" << std::setw(30) << "| numerical checks"
     << "| verdict\n";
  os << std::setw(4) << "" << std::setw(11) << "| feasible" << std::setw(15) << "| lower bound" << std::setw(15)
     << "upper bound" << std::setw(14) << "gap (m)" << std::setw(14) << "| optimum" << std::setw(10) << "P K"
     << std::setw(6) << "agree"
     << "| (from the bracket)\n";
  for (std::size_t i = 0; i < report.sequences.size(); ++i) {
    const SequenceVerification& v = report.sequences[i];
    const geometry::PathCertificate& c = v.planner_certificate;
    std::ostringstream gap;
    gap << std::scientific << std::setprecision(2) << v.certified_gap;
    const std::string checks =
        std::string(c.proposition1.pass ? "pass" : "FAIL") + " " + (c.kkt.pass ? "pass" : "FAIL");
    std::ostringstream feasible;
    if (v.feasible) {
      feasible << "yes";
    } else if (!c.endpoints) {
      feasible << "NO (ends)";
    } else {
      feasible << "NO " << std::scientific << std::setprecision(0) << v.max_violation_m;
    }
    os << std::setw(4) << i << "| " << std::setw(9) << feasible.str() << "| " << std::setw(13) << v.lower_bound
       << std::setw(15) << v.upper_bound << std::setw(14) << gap.str() << "| " << std::setw(12) << v.optimum
       << std::setw(10) << checks << std::setw(6) << (v.solvers_agree ? "yes" : "NO") << "| " << to_string(v.verdict)
       << "\n";
  }
  const bool flat_checks =
      std::any_of(report.sequences.begin(), report.sequences.end(), [](const SequenceVerification& v) {
        return v.verdict == SequenceVerdict::OptimalForSequence &&
               !(v.planner_certificate.proposition1.pass && v.planner_certificate.kkt.pass);
      });
  if (flat_checks) {
    os << "\nP or K fails on a row whose bracket closes: its length is proved optimal to the gap, but its\n"
          "handover points are further than the position tolerance from the stationary point (the length\n"
          "changes only to second order there); the distances are in the JSON's certificates.details\n";
  }
  if (std::isfinite(report.global_lower_bound)) {
    os << "\nover all sequences: rigorous lower bound " << report.global_lower_bound << " m; "
       << (report.optimal_over_all_sequences ? "optimal over all sequences, proved"
                                             : "optimality over all sequences not proved")
       << "\n";
  } else if (report.method == "paper") {
    os << "\nover all sequences: no rigorous bound (not every evaluated sequence was verified)\n";
  }
  const geometry::CertificateTolerance& t = options.certificate_tolerance;
  std::ostringstream tol;
  tol << std::defaultfloat << "relative " << t.relative << " + " << t.absolute << " m";
  os << "\nexact: every leg in its closed disk, decided exactly on the doubles with no tolerance; where it\n"
     << "  is not, NO with a rigorous bound on the distance (m) of the worst point from its disk\n"
     << "rigorous: lower bound <= optimum for the sequence <= upper bound (the path's length rounded up);\n"
     << "  optimal-for-sequence iff feasible and gap <= " << std::defaultfloat << options.optimality_tolerance
     << " x upper bound\n"
     << "numerical checks (not proofs): optimum = reference solver's length; P Proposition 1 and K KKT within "
     << tol.str() << ", directions " << t.direction << "; agree: solvers within " << options.agreement_tolerance
     << " relative\n";
  return os.str();
}

}  // namespace cellfly::verify
