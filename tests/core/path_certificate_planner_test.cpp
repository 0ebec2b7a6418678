#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdint>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/geometry/certificates.hpp"

namespace cellfly::core {
namespace {

// The paper planner's answers on seeded random instances (uniform and hex layouts): every
// handover region of the chosen sequence is non-empty, every handover point is in its lens and
// every leg in its disk, decided exactly with the default tolerance (the planner's own slack).
RC_GTEST_PROP(PlannerCertificates, PlannerPathsAreInsideTheirRegions, ()) {
  LayoutOptions options;
  options.layout = *rc::gen::element(Layout::Uniform, Layout::Hex);
  options.stations = *rc::gen::inRange<std::size_t>(3, 21);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const Scenario scenario = generate_instance(options, seed);
  paper::PaperPlanner planner;
  const PlanResult plan = planner.plan(scenario);
  RC_PRE(plan.feasible());
  RC_TAG(plan.sequence.size() >= 4 ? "long" : "short");

  const SequenceProblem problem = make_sequence_problem(scenario, plan.sequence);
  const geometry::PathCertificate c =
      geometry::certify_path(problem.start, problem.goal, problem.disks, plan.waypoints);
  RC_LOG() << scenario.name << "\n" << geometry::describe_failures(c);
  RC_ASSERT(c.endpoints);
  RC_ASSERT(c.handover_regions.pass);
  RC_ASSERT(c.inside.pass);
  RC_ASSERT(c.points.size() == plan.handovers.size());
}

}  // namespace
}  // namespace cellfly::core
