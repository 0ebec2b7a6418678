#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdint>
#include <sstream>
#include <string>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/geometry/certificates.hpp"
#include "cellfly/verify/dual_bound.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/nlopt_sequence_solver.hpp"
#include "core/support/random_sequences.hpp"
#include "support/seeded_property.hpp"

namespace cellfly::verify {
namespace {

using cellfly::testing::check_seeded;
using cellfly::testing::uniform_in;

std::string describe(const std::vector<int>& sequence, std::uint64_t seed, std::size_t stations) {
  std::ostringstream os;
  os << "instance seed " << seed << " L " << stations << " sequence [";
  for (std::size_t i = 0; i < sequence.size(); ++i) os << (i ? "," : "") << sequence[i];
  os << "]";
  return os.str();
}

// On seeded random instances and random feasible sequences of their association graph:
// Ipopt and NLopt (SLSQP) agree on the optimum of P3(B) to 1e-7 relative; the dual bound at
// Ipopt's answer is <= Ipopt's length <= the alternating iteration's length; every exact
// certificate passes on Ipopt's path.
TEST(SolverAgreementProperty, IpoptNloptBoundsAndCertificatesOnRandomSequences) {
  int with_sequence = 0;
  check_seeded(
      [&] {
        const auto index = *uniform_in<std::uint64_t>(0, 1u << 30);
        const auto stations = *uniform_in<std::size_t>(3, 17);
        core::LayoutOptions o;
        o.stations = stations;
        o.layout = index % 2 == 0 ? core::Layout::Uniform : core::Layout::Hex;
        const std::uint64_t seed = core::instance_seed(31, index);
        const core::Scenario sc = core::generate_instance(o, seed);
        const core::AssociationGraph graph(sc);
        core::Rng rng(seed);
        const auto sequence = cellfly::testing::random_sequence(graph, rng, 10);
        RC_PRE(sequence.has_value());
        ++with_sequence;
        const std::string where = describe(*sequence, seed, stations);
        const core::SequenceProblem problem = core::make_sequence_problem(sc, *sequence);

        const core::paper::AlternatingResult planner = core::paper::alternate_handovers(problem);
        const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
        const SequenceSolution ipopt = solve_with_ipopt(problem, &warm);
        const SequenceSolution nlopt = solve_with_nlopt(problem, &warm);
        RC_ASSERT(ipopt.success);
        RC_ASSERT(nlopt.success);
        if (relative_difference(ipopt.length, nlopt.length) > 1e-7) {
          RC_FAIL(where + ": ipopt " + std::to_string(ipopt.length) + " nlopt " + std::to_string(nlopt.length) +
                  " (" + ipopt.formulation + " / " + nlopt.formulation + ")");
        }

        const DualBound lb = dual_bound_from_path(problem, ipopt.points, &ipopt.multipliers);
        const double bound = std::max(lb.lower_bound, ipopt.lower_bound);
        RC_ASSERT(bound <= ipopt.length * (1.0 + 1e-12));
        RC_ASSERT(bound <= nlopt.length * (1.0 + 1e-12));
        if (!(ipopt.length <= planner.length * (1.0 + 1e-9))) {
          RC_FAIL(where + ": ipopt " + std::to_string(ipopt.length) + " above the planner " +
                  std::to_string(planner.length));
        }

        const geometry::PathCertificate c =
            geometry::certify_path(problem.start, problem.goal, problem.disks, ipopt.points);
        if (!c.pass()) RC_FAIL(where + ": " + geometry::describe_failures(c));
      },
      20261213, 300);
  EXPECT_GE(with_sequence, 250);
}

}  // namespace
}  // namespace cellfly::verify
