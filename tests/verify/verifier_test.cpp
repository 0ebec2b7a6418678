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

// Two disks of radius 5 at (0,0), (8,0); start (0,-4.5), goal (8,-4.5): by hand the optimum
// turns at the lower corner (4,-3), exactly a double, length 2 sqrt(18.25).
const SequenceProblem kTurn{{0.0, -4.5}, {8.0, -4.5}, {{{0.0, 0.0}, 5.0}, {{8.0, 0.0}, 5.0}}};
const double kTurnLength = 2.0 * std::sqrt(18.25);

TEST(Verifier, OptimalPathIsCertified) {
  const auto planner = path_of({kTurn.start, {4.0, -3.0}, kTurn.goal});
  const SequenceVerification v = verify_sequence(kTurn, {0, 1}, planner, default_solvers(), {});
  EXPECT_NEAR(v.optimum, kTurnLength, 1e-11);
  EXPECT_LE(v.lower_bound, kTurnLength);
  EXPECT_NEAR(v.lower_bound, kTurnLength, 1e-9);
  EXPECT_LT(v.certified_gap, 1e-9);
  EXPECT_EQ(v.verdict, SequenceVerdict::OptimalForSequence);
  EXPECT_TRUE(v.feasible);
  EXPECT_EQ(v.max_violation_m, 0.0);
  EXPECT_LE(v.lower_bound, v.upper_bound);
  EXPECT_TRUE(v.planner_certificate.pass());
  EXPECT_TRUE(v.optimum_certificate.pass());
}

// The upper corner (4, 3) is feasible but longer: 2 sqrt(16 + 56.25) = 17. The gap the layer
// proves must be at least the true excess and the verdict suboptimal; the KKT certificate
// must fail at that corner (the bend points away from the normal cone).
TEST(Verifier, WrongCornerIsSuboptimalWithAProvedGap) {
  const auto planner = path_of({kTurn.start, {4.0, 3.0}, kTurn.goal});
  const SequenceVerification v = verify_sequence(kTurn, {0, 1}, planner, default_solvers(), {});
  const double excess = 17.0 - kTurnLength;
  EXPECT_EQ(v.verdict, SequenceVerdict::Suboptimal);
  EXPECT_GE(v.certified_gap, excess * (1 - 1e-9));
  EXPECT_LE(v.lower_bound, kTurnLength);
  EXPECT_TRUE(v.planner_certificate.inside.pass);
  EXPECT_FALSE(v.planner_certificate.kkt.pass);
}

// Unit disks at (0,0), (1.6,0) meet at (0.8, -0.6), which is not a double: the doubles nearest
// it lie outside both circles, |p|^2 = 1 + 2^-54 (by hand, in rationals), so 2^-55 m out to
// first order. Feasibility is decided with no tolerance: the path is infeasible, with a
// rigorous bound on the violation, even though it passes the tolerance check.
TEST(Verifier, CornerOneRoundingOutsideIsInfeasibleWithItsViolationBounded) {
  const SequenceProblem unit{{0.0, -0.9}, {1.6, -0.9}, {{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}}};
  const auto planner = path_of({unit.start, {0.8, -0.6}, unit.goal});
  const SequenceVerification v = verify_sequence(unit, {0, 1}, planner, default_solvers(), {});
  EXPECT_FALSE(v.feasible);
  EXPECT_TRUE(v.within_tolerance);
  EXPECT_EQ(v.verdict, SequenceVerdict::InfeasiblePath);
  EXPECT_GE(v.max_violation_m, std::ldexp(1.0, -55) * (1.0 - 1e-6));
  EXPECT_LE(v.max_violation_m, 1e-15);
  // The reference solver's path, moved inside by ulps, is feasible exactly.
  EXPECT_TRUE(v.optimum_feasible);
}

TEST(Verifier, ScenarioReportStartsWithThePlannersSequence) {
  const core::Scenario sc = core::make_scenario({{0, 0}, {8, 0}}, 5.0, {0.0, -4.5}, {8.0, -4.5});
  const VerificationReport report = verify_scenario(sc);
  ASSERT_TRUE(report.plan.feasible());
  ASSERT_FALSE(report.sequences.empty());
  EXPECT_EQ(report.sequences.front().sequence, report.plan.sequence);
  EXPECT_EQ(report.verdict, "optimal-for-sequence");
  const auto doc = report_to_json(report, sc);
  EXPECT_NEAR(doc["planner_length"].get<double>(), kTurnLength, 1e-9);
  EXPECT_EQ(doc["sequences"][0]["feasible"], true);
  EXPECT_EQ(doc["sequences"][0]["max_violation_m"], 0.0);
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
