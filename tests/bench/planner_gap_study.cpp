// How far the paper's alternating iteration stops above the exact optimum of its own sequence
// (docs/verification.md, "The planner gap"). On seeded random instances, for the planner's
// chosen sequence and for random feasible sequences of the association graph, it compares
// core::paper::alternate_handovers with the optimum of P3(B) (Ipopt and the bend-point solver
// core::sequence_exact; the shorter of the two, which must agree) and prints the distribution
// of the relative excess. The sequences with an excess above 1e-6 are listed, fewest stations
// first; each becomes a scenario of only its stations (in sequence order), and the first on
// which `cellfly verify --no-bound` reports that sequence "suboptimal" is printed (and written
// to FILE with --save FILE).
//
//   ninja -C build planner_gap_study
//   ./build/tests/bench/planner_gap_study [--instances 60] [--seed 2026] [--stations 4,6,8,12,16,20]
//       [--random 4] [--save examples/scenarios/planner-gap-smallest.json]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../core/support/random_sequences.hpp"
#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/paper/alternating_iteration.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/sequence_exact/sequence_exact.hpp"
#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/verifier.hpp"

namespace {

using namespace cellfly;

struct Args {
  int instances = 60;
  std::uint64_t seed = 2026;
  std::vector<std::size_t> stations{4, 6, 8, 12, 16, 20};
  int random_sequences = 4;
  std::string save;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", key.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (key == "--instances") {
      a.instances = std::stoi(value());
    } else if (key == "--seed") {
      a.seed = std::stoull(value());
    } else if (key == "--random") {
      a.random_sequences = std::stoi(value());
    } else if (key == "--save") {
      a.save = value();
    } else if (key == "--stations") {
      a.stations.clear();
      std::stringstream ss(value());
      for (std::string item; std::getline(ss, item, ',');) a.stations.push_back(std::stoul(item));
    } else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return a;
}

struct Record {
  bool chosen = false;       // the planner's own sequence (else a random feasible one)
  std::size_t stations = 0;  // L of the instance
  std::uint64_t seed = 0;
  std::vector<int> sequence;
  double planner = 0.0;
  double ipopt = 0.0;
  double exact = 0.0;
  double excess = 0.0;  // (planner - optimum) / optimum
  double solver_difference = 0.0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

void print_distribution(const char* label, const std::vector<const Record*>& rows) {
  std::vector<double> x;
  int above9 = 0;
  int above6 = 0;
  for (const Record* r : rows) {
    x.push_back(r->excess);
    above9 += r->excess > 1e-9 ? 1 : 0;
    above6 += r->excess > 1e-6 ? 1 : 0;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, x.size()));
  std::printf("%-26s %6zu  %9.4f  %9.4f  %10.2e  %10.2e  %10.2e\n", label, x.size(), above9 / n, above6 / n,
              quantile(x, 0.5), quantile(x, 0.95), x.empty() ? 0.0 : *std::max_element(x.begin(), x.end()));
}

Record measure(const core::Scenario& sc, const std::vector<int>& sequence) {
  Record r;
  r.sequence = sequence;
  const core::SequenceProblem problem = core::make_sequence_problem(sc, sequence);
  const core::paper::AlternatingResult alt = core::paper::alternate_handovers(problem);
  const std::vector<core::Vec2> warm(alt.points.begin() + 1, alt.points.end() - 1);
  const verify::SequenceSolution ipopt = verify::solve_with_ipopt(problem, &warm);
  const core::sequence_exact::SequenceOptimum exact = core::sequence_exact::solve_sequence_exactly(problem);
  r.planner = alt.length;
  r.ipopt = ipopt.length;
  r.exact = exact.length;
  const double optimum = std::min(ipopt.feasible ? ipopt.length : exact.length, exact.length);
  r.excess = (alt.length - optimum) / optimum;
  r.solver_difference = verify::relative_difference(ipopt.length, exact.length);
  return r;
}

/// The instance reduced to the stations of `sequence`, in sequence order.
core::Scenario sub_scenario(const core::Scenario& sc, const std::vector<int>& sequence, const std::string& name) {
  core::Scenario out = sc;
  out.name = name;
  out.stations.clear();
  for (const int s : sequence) out.stations.push_back(sc.stations[static_cast<std::size_t>(s)]);
  return out;
}

std::string sequence_text(const std::vector<int>& s) {
  std::string out;
  for (const int v : s) out += (out.empty() ? "" : ",") + std::to_string(v);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse_args(argc, argv);
  std::vector<Record> records;
  std::vector<core::Scenario> scenarios;  // parallel to records
  int feasible = 0;
  for (const std::size_t l : args.stations) {
    for (int i = 0; i < args.instances; ++i) {
      core::LayoutOptions o;
      o.stations = l;
      o.layout = i % 2 == 0 ? core::Layout::Uniform : core::Layout::Hex;
      const std::uint64_t seed = core::instance_seed(args.seed + l, static_cast<std::uint64_t>(i));
      const core::Scenario sc = core::generate_instance(o, seed);
      const core::AssociationGraph graph(sc);
      if (graph.feasibility() != core::PlanStatus::Planned) continue;
      ++feasible;
      core::paper::PaperPlanner planner;
      const core::PlanResult plan = planner.plan(sc);
      std::vector<std::vector<int>> sequences{plan.sequence};
      core::Rng rng(seed ^ 0x5eedULL);
      for (int k = 0; k < args.random_sequences; ++k) {
        if (auto s = testing::random_sequence(graph, rng, 12)) {
          if (std::find(sequences.begin(), sequences.end(), *s) == sequences.end()) sequences.push_back(*s);
        }
      }
      for (std::size_t k = 0; k < sequences.size(); ++k) {
        Record r = measure(sc, sequences[k]);
        r.chosen = k == 0;
        r.stations = l;
        r.seed = seed;
        records.push_back(std::move(r));
        scenarios.push_back(sc);
      }
    }
  }

  std::printf("planner gap study: seed %llu, %d instances per L, %d random sequences each, %d feasible\n",
              static_cast<unsigned long long>(args.seed), args.instances, args.random_sequences, feasible);
  std::printf("relative excess (alternating iteration - optimum) / optimum of the same sequence\n\n");
  std::printf("%-26s %6s  %9s  %9s  %10s  %10s  %10s\n", "sequences", "count", ">1e-9", ">1e-6", "median", "p95",
              "max");
  std::vector<const Record*> chosen;
  std::vector<const Record*> random;
  std::vector<const Record*> all;
  for (const Record& r : records) {
    (r.chosen ? chosen : random).push_back(&r);
    all.push_back(&r);
  }
  print_distribution("planner's chosen", chosen);
  print_distribution("random feasible", random);
  print_distribution("all", all);
  for (const std::size_t l : args.stations) {
    std::vector<const Record*> rows;
    for (const Record& r : records) {
      if (r.stations == l) rows.push_back(&r);
    }
    print_distribution(("  L = " + std::to_string(l)).c_str(), rows);
  }
  double worst_solver_difference = 0.0;
  for (const Record& r : records) worst_solver_difference = std::max(worst_solver_difference, r.solver_difference);
  std::printf("\nlargest relative difference Ipopt vs bend-point solver: %.2e\n", worst_solver_difference);

  // Smallest examples: fewest stations in the sequence, then the largest excess.
  std::vector<std::size_t> gaps;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].excess > 1e-6) gaps.push_back(i);
  }
  std::stable_sort(gaps.begin(), gaps.end(), [&](std::size_t a, std::size_t b) {
    if (records[a].sequence.size() != records[b].sequence.size()) {
      return records[a].sequence.size() < records[b].sequence.size();
    }
    return records[a].excess > records[b].excess;
  });
  std::printf("\nsequences with excess > 1e-6: %zu\n", gaps.size());
  for (std::size_t k = 0; k < std::min<std::size_t>(gaps.size(), 8); ++k) {
    const Record& r = records[gaps[k]];
    std::printf("  %zu stations [%s] of L=%zu seed %llu (%s): planner %.9f ipopt %.9f exact %.9f excess %.3e\n",
                r.sequence.size(), sequence_text(r.sequence).c_str(), r.stations,
                static_cast<unsigned long long>(r.seed), r.chosen ? "chosen" : "random", r.planner, r.ipopt, r.exact,
                r.excess);
  }

  // The smallest reduced scenario (the sequence's stations in sequence order) on which
  // verify_scenario, as `cellfly verify --no-bound` runs it (every simple sequence evaluated),
  // reports that sequence "suboptimal". With branch and bound it is pruned: a shorter sequence
  // exists (see docs/verification.md).
  std::vector<int> order;
  for (const std::size_t g : gaps) {
    const Record& r = records[g];
    const core::Scenario sub = sub_scenario(scenarios[g], r.sequence, "planner-gap-smallest");
    order.resize(sub.stations.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    core::paper::SequenceSearchOptions exhaustive;  // `cellfly verify --no-bound`: every sequence
    exhaustive.branch_and_bound = false;
    const verify::VerificationReport report = verify::verify_scenario(sub, exhaustive);
    const auto row = std::find_if(report.sequences.begin(), report.sequences.end(),
                                  [&](const verify::SequenceVerification& v) { return v.sequence == order; });
    if (row == report.sequences.end() || row->verdict != verify::SequenceVerdict::Suboptimal) continue;
    std::printf("\nsmallest scenario showing the gap: %zu stations (from L=%zu seed %llu, sequence [%s])\n",
                sub.stations.size(), r.stations, static_cast<unsigned long long>(r.seed),
                sequence_text(r.sequence).c_str());
    std::printf("  verify row %td of %zu: planner %.9f optimum %.9f lower bound %.9f gap %.6f m (%.3e relative)\n",
                row - report.sequences.begin(), report.sequences.size(), row->planner_length, row->optimum,
                row->lower_bound, row->certified_gap, row->relative_gap);
    std::printf("  planner's choice [%s] length %.9f, verdict %s\n", sequence_text(report.plan.sequence).c_str(),
                report.plan.length, report.verdict.c_str());
    if (!args.save.empty()) {
      std::ofstream out(args.save);
      out << core::scenario_to_json(sub) << "\n";
      std::printf("  saved to %s\n", args.save.c_str());
    }
    break;
  }
  return 0;
}
