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
// certificate passes on Ipopt's path. Four shards of 75 cases (seeds of their own), so that
// ctest runs them side by side: under the sanitizers one shard takes about half a minute.
class SolverAgreementProperty : public ::testing::TestWithParam<int> {};

TEST_P(SolverAgreementProperty, IpoptNloptBoundsAndCertificatesOnRandomSequences) {
  constexpr int kCases = 75;
  int checked = 0;
  int single_arc_touches = 0;  // paths whose only Proposition 1 failures are merged runs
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
          RC_FAIL(where + ": ipopt " + std::to_string(ipopt.length) + " nlopt " + std::to_string(nlopt.length) +
                  " (" + ipopt.formulation + " / " + nlopt.formulation + ")");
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
        const bool others = c.endpoints && c.handover_regions.pass && c.inside.pass && c.kkt.pass;
        if (!others) RC_FAIL(where + ": " + geometry::describe_failures(c));
        // Proposition 1 is the paper's claim for optima whose legs do not vanish. Where a run of
        // handover points coincides, the optimum may touch one circle only (the hand case
        // three-disks-zero-leg, docs/verification.md): there the KKT certificate, which has
        // passed, is the one that applies.
        bool touch = false;
        for (const geometry::HandoverPointCertificate& p : c.points) {
          if (p.proposition1.pass) continue;
          if (p.group_first == p.group_last) RC_FAIL(where + ": " + geometry::describe_failures(c));
          touch = true;
        }
        single_arc_touches += touch ? 1 : 0;
        ++checked;
      },
      20261213 + static_cast<std::uint64_t>(GetParam()), kCases);
  EXPECT_GE(checked, kCases * 5 / 6);
  // Most sequences have no vanished leg: the exception must stay one.
  EXPECT_LT(single_arc_touches, checked / 2);
  ::testing::Test::RecordProperty("paths_with_single_arc_touch", single_arc_touches);
  ::testing::Test::RecordProperty("paths_checked", checked);
  std::ostringstream worst;
  worst << worst_difference;
  ::testing::Test::RecordProperty("max_ipopt_nlopt_relative_difference", worst.str());
}

INSTANTIATE_TEST_SUITE_P(Shards, SolverAgreementProperty, ::testing::Range(0, 4));

}  // namespace
}  // namespace cellfly::verify
