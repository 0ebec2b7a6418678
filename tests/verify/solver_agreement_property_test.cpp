#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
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
// certificate passes on Ipopt's path, Proposition 1 included (point by point, as the paper
// states it). Four shards of 75 cases (seeds of their own), so that
// ctest runs them side by side: under the sanitizers one shard takes about half a minute.
class SolverAgreementProperty : public ::testing::TestWithParam<int> {};

TEST_P(SolverAgreementProperty, IpoptNloptBoundsAndCertificatesOnRandomSequences) {
  constexpr int kCases = 75;
  int checked = 0;
  int bend_not_located = 0;  // optima with a run of coincident points whose bend Proposition 1 does not locate
  double worst_difference = 0.0;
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
        const std::string where = describe(*sequence, seed, stations);
        const core::SequenceProblem problem = core::make_sequence_problem(sc, *sequence);

        const core::paper::AlternatingResult planner = core::paper::alternate_handovers(problem);
        const std::vector<Vec2> warm(planner.points.begin() + 1, planner.points.end() - 1);
        const SequenceSolution ipopt = solve_with_ipopt(problem, &warm);
        const SequenceSolution nlopt = solve_with_nlopt(problem, &warm);
        if (!ipopt.success || !nlopt.success) {
          RC_FAIL(where + ": ipopt " + ipopt.status + " feasible " + std::to_string(ipopt.feasible) + " (" +
                  ipopt.formulation + "), nlopt " + nlopt.status + " feasible " + std::to_string(nlopt.feasible) +
                  " (" + nlopt.formulation + ")");
        }
        worst_difference = std::max(worst_difference, relative_difference(ipopt.length, nlopt.length));
        if (relative_difference(ipopt.length, nlopt.length) > 1e-7) {
          RC_FAIL(where + ": ipopt " + std::to_string(ipopt.length) + " nlopt " + std::to_string(nlopt.length) + " (" +
                  ipopt.formulation + " / " + nlopt.formulation + ")");
        }

        const DualBound lb = dual_bound_from_path(problem, ipopt.points, &ipopt.multipliers);
        const double bound = std::max(lb.lower_bound, ipopt.lower_bound);
        // The solvers' points are feasible within the geometry tolerance (a hair outside a disk
        // by max_violation): moving each into its lens changes the length by at most twice
        // that, so such a path may undercut the optimum, and the bound, by that much.
        auto undercut = [&](const SequenceSolution& s) {
          return 2.0 * static_cast<double>(problem.disks.size()) * std::max(0.0, s.max_violation);
        };
        if (!(bound <= ipopt.length * (1.0 + 1e-12) + undercut(ipopt) &&
              bound <= nlopt.length * (1.0 + 1e-12) + undercut(nlopt))) {
          std::ostringstream os;
          os.precision(17);
          os << where << ": bound " << bound << " above ipopt " << ipopt.length << " / nlopt " << nlopt.length
             << " (violation " << ipopt.max_violation << " m; " << ipopt.formulation << ")";
          RC_FAIL(os.str());
        }
        if (ipopt.length - bound > 1e-8 * ipopt.length) {
          RC_FAIL(where + ": dual bound " + std::to_string(bound) + " does not close on ipopt " +
                  std::to_string(ipopt.length));
        }
        if (!(ipopt.length <= planner.length * (1.0 + 1e-9))) {
          RC_FAIL(where + ": ipopt " + std::to_string(ipopt.length) + " above the planner " +
                  std::to_string(planner.length));
        }

        const geometry::PathCertificate c =
            geometry::certify_path(problem.start, problem.goal, problem.disks, ipopt.points);
        if (!c.pass()) RC_FAIL(where + ": " + geometry::describe_failures(c));
        // Proposition 1 holds at every point of an optimum. Where a run of handover points
        // coincides it holds trivially (a coincident neighbour is in line), and the optimum may
        // touch one circle only (the hand case three-disks-zero-leg, docs/verification.md): the
        // proposition then does not locate the bend, which KKT (passed above) does pin down.
        bool unlocated = false;
        for (const geometry::HandoverPointCertificate& p : c.points) {
          if (p.proposition1.locates_bend) continue;
          if (!p.proposition1.coincident) RC_FAIL(where + ": a single point whose bend is not located");
          unlocated = true;
        }
        bend_not_located += unlocated ? 1 : 0;
        ++checked;
      },
      20261213 + static_cast<std::uint64_t>(GetParam()), kCases);
  EXPECT_GE(checked, kCases * 5 / 6);
  // Most sequences have no vanished leg: such optima must stay the exception.
  EXPECT_LT(bend_not_located, checked / 2);
  ::testing::Test::RecordProperty("optima_where_proposition1_does_not_locate_the_bend", bend_not_located);
  ::testing::Test::RecordProperty("paths_checked", checked);
  std::ostringstream worst;
  worst << worst_difference;
  ::testing::Test::RecordProperty("max_ipopt_nlopt_relative_difference", worst.str());
}

INSTANTIATE_TEST_SUITE_P(Shards, SolverAgreementProperty, ::testing::Range(0, 4));

}  // namespace
}  // namespace cellfly::verify
