// A tightness proof for one map, through the library: the paper planner's answer, the exact
// optimum and a proved lower bound for its association sequence, the CGAL certificates, and
// the exact optimum over all paths (the visibility method) for comparison.
//
//   build/examples/certify_plan [SCENARIO]      (default: examples/scenarios/default.json)
#include <cstdio>
#include <exception>
#include <string>

#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/verify/verifier.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : CELLFLY_EXAMPLES_DIR "/scenarios/default.json";
  try {
    const cellfly::core::Scenario scenario = cellfly::core::load_scenario(path);
    const cellfly::verify::VerificationReport report = cellfly::verify::verify_scenario(scenario);
    if (!report.plan.feasible()) {
      std::printf("%s: infeasible (%s)\n", path.c_str(), std::string(to_string(report.plan.status)).c_str());
      return 0;
    }
    const cellfly::verify::SequenceVerification& chosen = report.sequences.front();
    const cellfly::core::PlanResult optimum = cellfly::core::visibility::VisibilityPlanner().plan(scenario);
    std::printf("planner length         %.9f m\n", chosen.planner_length);
    std::printf("sequence optimum       %.9f m (reference solver, numerical)\n", chosen.optimum);
    std::printf("proved lower bound     %.9f m (directed rounding)\n", chosen.lower_bound);
    std::printf("proved upper bound     %.9f m (the path's length rounded up)\n", chosen.upper_bound);
    std::printf("certified gap          %.3e m (%.3e relative)\n", chosen.certified_gap, chosen.relative_gap);
    std::printf("certificates (optimum) %s\n", chosen.optimum_certificate.pass() ? "pass" : "fail");
    std::printf("optimum over all paths %.9f m\n", optimum.length);
    std::printf("verdict                %s\n", report.verdict.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certify_plan: %s\n", e.what());
    return 2;
  }
  return 0;
}
