#pragma once

#include <cmath>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::bench {

/// A fixed chain of n disks (R = 500 m, 800 m apart along a gentle wave), start in the first
/// and goal in the last: the paper iteration meets both turning and non-turning handovers.
inline core::SequenceProblem wave_chain(int n) {
  core::SequenceProblem p;
  for (int i = 0; i < n; ++i) {
    p.disks.push_back({{800.0 * i, 300.0 * std::sin(0.7 * i)}, 500.0});
  }
  p.start = p.disks.front().center + core::Vec2(-200.0, 100.0);
  p.goal = p.disks.back().center + core::Vec2(200.0, -100.0);
  return p;
}

/// A seeded chain of 20 disks (R = 500 m), centres 800 m apart along x with a zig-zag of up
/// to +-200 m, start and goal inside the end disks.
inline core::SequenceProblem zigzag_chain20(std::uint64_t seed) {
  core::Rng rng(seed);
  core::SequenceProblem p;
  for (int k = 0; k < 20; ++k) {
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    p.disks.push_back({{800.0 * k, side * rng.uniform(0.0, 200.0)}, 500.0});
  }
  p.start = p.disks.front().center + core::Vec2(-300.0, rng.uniform(-200.0, 200.0));
  p.goal = p.disks.back().center + core::Vec2(300.0, rng.uniform(-200.0, 200.0));
  return p;
}

/// Seeded paper-size instances (3 km x 3 km, R = 500 m) with L stations; only the first
/// `count` that are feasible under `keep`.
template <typename Keep>
std::vector<core::Scenario> paper_instances(std::size_t stations, std::size_t count, Keep keep,
                                            core::Layout layout = core::Layout::Uniform) {
  std::vector<core::Scenario> out;
  core::LayoutOptions o;
  o.stations = stations;
  o.layout = layout;
  for (std::uint64_t i = 0; out.size() < count && i < 100000; ++i) {
    core::Scenario sc = core::generate_instance(o, core::instance_seed(2021, i));
    if (keep(sc)) out.push_back(std::move(sc));
  }
  return out;
}

}  // namespace cellfly::bench
