#include <gtest/gtest.h>

#include <cmath>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/verify/report_json.hpp"
#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {
namespace {

core::paper::AlternatingResult path_of(std::vector<Vec2> points) {
  core::paper::AlternatingResult r;
  r.points = std::move(points);
  r.length = core::polyline_length(r.points);
  return r;
}

// Two unit disks at (0,0), (1.6,0); start (0,-0.9), goal (1.6,-0.9): by hand the optimum turns
// at the lower corner (0.8,-0.6), length 2 sqrt(0.73).
const SequenceProblem kTurn{{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}};

TEST(Verifier, OptimalPathIsCertified) {
  const auto planner = path_of({kTurn.start, {0.8, -0.6}, kTurn.goal});
  const SequenceVerification v = verify_sequence(kTurn, {0, 1}, planner, default_solvers(), {});
  EXPECT_NEAR(v.optimum, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_LE(v.lower_bound, v.optimum * (1 + 1e-12));
  EXPECT_NEAR(v.lower_bound, 2.0 * std::sqrt(0.73), 1e-9);
  EXPECT_LT(v.certified_gap, 1e-9);
  EXPECT_EQ(v.verdict, SequenceVerdict::OptimalForSequence);
  EXPECT_TRUE(v.feasible);
  EXPECT_LE(v.lower_bound, v.upper_bound);
  EXPECT_TRUE(v.planner_certificate.pass());
  EXPECT_TRUE(v.optimum_certificate.pass());
}

// The upper corner (0.8, 0.6) is feasible but longer: 2 sqrt(0.64 + 2.25). The gap the layer
// proves must be at least the true excess and the verdict suboptimal; the KKT certificate
// must fail at that corner (the bend points away from the normal cone).
TEST(Verifier, WrongCornerIsSuboptimalWithAProvedGap) {
  const auto planner = path_of({kTurn.start, {0.8, 0.6}, kTurn.goal});
  const SequenceVerification v = verify_sequence(kTurn, {0, 1}, planner, default_solvers(), {});
  const double excess = 2.0 * std::sqrt(0.64 + 2.25) - 2.0 * std::sqrt(0.73);
  EXPECT_EQ(v.verdict, SequenceVerdict::Suboptimal);
  EXPECT_GE(v.certified_gap, excess * (1 - 1e-9));
  EXPECT_LE(v.lower_bound, 2.0 * std::sqrt(0.73) * (1 + 1e-12));
  EXPECT_TRUE(v.planner_certificate.inside.pass);
  EXPECT_FALSE(v.planner_certificate.kkt.pass);
}

TEST(Verifier, ScenarioReportStartsWithThePlannersSequence) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {1.6, 0}}, 1.0, {0.0, -0.9}, {1.6, -0.9});
  const VerificationReport report = verify_scenario(sc);
  ASSERT_TRUE(report.plan.feasible());
  ASSERT_FALSE(report.sequences.empty());
  EXPECT_EQ(report.sequences.front().sequence, report.plan.sequence);
  EXPECT_EQ(report.verdict, "optimal-for-sequence");
  const auto doc = report_to_json(report, sc);
  EXPECT_NEAR(doc["planner_length"].get<double>(), 2.0 * std::sqrt(0.73), 1e-9);
  EXPECT_EQ(doc["sequences"][0]["certificates"]["inside"], "pass");
}

TEST(Verifier, InfeasibleScenarioHasNothingToVerify) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {5, 0}}, 1.0, {0, 0}, {5, 0});
  const VerificationReport report = verify_scenario(sc);
  EXPECT_FALSE(report.plan.feasible());
  EXPECT_TRUE(report.sequences.empty());
  EXPECT_EQ(report.verdict, "infeasible");
}

// On seeded random instances: LB <= every solver's optimum <= planner (tolerances 1e-9), and
// every certificate passes on the reference optimum.
TEST(Verifier, BoundsOrderAndCertificatesOnRandomInstances) {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    core::LayoutOptions o;
    o.stations = 12;
    o.layout = seed % 2 ? core::Layout::Hex : core::Layout::Uniform;
    const core::Scenario sc = core::generate_instance(o, core::instance_seed(99, seed));
    const VerificationReport report = verify_scenario(sc);
    for (const SequenceVerification& v : report.sequences) {
      ++checked;
      for (const SequenceSolution& s : v.solutions) {
        EXPECT_LE(v.lower_bound, s.length * (1 + 1e-9)) << s.solver << " seed " << seed;
      }
      EXPECT_LE(v.optimum, v.planner_length * (1 + 1e-9)) << "seed " << seed;
      EXPECT_TRUE(v.optimum_certificate.pass()) << geometry::describe_failures(v.optimum_certificate);
      EXPECT_TRUE(v.planner_certificate.inside.pass) << "seed " << seed;
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace cellfly::verify
