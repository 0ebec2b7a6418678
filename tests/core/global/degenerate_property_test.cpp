// global (both searches), visibility and the paper's planner agree on degenerate geometry built
// from exactly representable coordinates (tests/support/degenerate_families.hpp): the same
// feasibility, lengths within 1e-9 relative, every path inside the coverage, and no fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "support/degenerate_families.hpp"
#include "support/exact_path_violation.hpp"
#include "support/plan_invariants.hpp"

namespace cellfly::core::global {
namespace {

using cellfly::testing::exact_path_violation;

using cellfly::testing::degenerate_case;
using cellfly::testing::DegenerateCase;

std::string describe(const Scenario& sc) {
  std::ostringstream os;
  os.precision(17);
  os << "{\"stations\":[";
  for (std::size_t i = 0; i < sc.stations.size(); ++i) {
    os << (i ? "," : "") << "[" << sc.stations[i].position.x() << "," << sc.stations[i].position.y() << "]";
  }
  os << "],\"radii\":[";
  for (std::size_t i = 0; i < sc.stations.size(); ++i) os << (i ? "," : "") << sc.stations[i].radius;
  os << "],\"start\":[" << sc.start.x() << "," << sc.start.y() << "],\"goal\":[" << sc.goal.x() << "," << sc.goal.y()
     << "]}";
  return os.str();
}

// "" when the answers agree, else what differs.
std::string disagreement(const Scenario& sc, const PlanResult& reference, const PlanResult& r,
                         const std::string& name) {
  std::ostringstream why;
  why.precision(17);
  if (r.stats.fallbacks != 0) why << name << " fell back; ";
  if (r.feasible() != reference.feasible()) {
    why << name << " " << to_string(r.status) << " vs visibility " << to_string(reference.status) << "; ";
    return why.str();
  }
  if (!r.feasible()) return why.str();
  const double scale = std::max(1.0, reference.length);
  if (!(std::abs(r.length - reference.length) <= 1e-9 * scale)) {
    why << name << " length " << r.length << " vs visibility " << reference.length << "; ";
  }
  const std::string bad = cellfly::testing::plan_violation(sc, r);
  if (!bad.empty()) why << name << ": " << bad << "; ";
  // Start and goal are exactly covered in these families, and every other point is the
  // method's: the path must lie in the union exactly.
  if (const double v = exact_path_violation(sc, r); v > 0.0)
    why << name << " leaves the coverage by up to " << v << " m; ";
  return why.str();
}

TEST(DegenerateGeometry, AllExactMethodsAgreeOnExactlyRepresentableFamilies) {
  const int cases = std::getenv("CELLFLY_DEGENERATE_CASES") ? std::atoi(std::getenv("CELLFLY_DEGENERATE_CASES")) : 2200;
  std::map<std::string, int> failures_by_family;
  std::map<std::string, int> cases_by_family;
  std::ostringstream report;
  int failures = 0;
  int feasible = 0;
  for (int i = 0; i < cases; ++i) {
    const DegenerateCase c = degenerate_case(16, i);
    const Scenario& sc = c.scenario;
    ++cases_by_family[c.family];
    std::string why;
    const PlanResult vis = visibility::VisibilityPlanner().plan(sc);
    feasible += vis.feasible() ? 1 : 0;
    why += disagreement(sc, vis, vis, "visibility");
    for (const auto search : {GlobalOptions::Search::Intervals, GlobalOptions::Search::Corners}) {
      GlobalOptions options;
      options.search = search;
      options.landmarks_from_corners = 0;
      const GlobalNetwork net(sc, options);
      const PlanResult r = net.query(sc.start, sc.goal);
      why +=
          disagreement(sc, vis, r, search == GlobalOptions::Search::Intervals ? "global/intervals" : "global/corners");
    }
    const PlanResult paper = paper::PaperPlanner().plan(sc);
    why += disagreement(sc, vis, paper, "paper");
    if (!why.empty()) {
      ++failures;
      ++failures_by_family[c.family];
      if (failures <= 20) report << c.family << " #" << i << ": " << why << "\n  " << describe(sc) << "\n";
    }
  }
  std::ostringstream summary;
  for (const auto& [family, n] : cases_by_family) {
    summary << family << " " << failures_by_family[family] << "/" << n << "  ";
  }
  EXPECT_EQ(failures, 0) << summary.str() << "\n" << report.str();
  // The families are meant to be mostly feasible: a generator that makes only infeasible cases
  // would test nothing.
  EXPECT_GT(feasible, cases / 2);
}

}  // namespace
}  // namespace cellfly::core::global
