#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "cellfly/core/scenario.hpp"

namespace cellfly::core {

enum class Layout {
  Uniform,  ///< stations uniform in a width x height box (the paper's 3 km x 3 km maps)
  Hex,      ///< hexagonal sites at inter-site distance isd, jittered, some sites missing
};
Layout parse_layout(std::string_view name);  ///< "uniform" | "hex"; throws std::invalid_argument
std::string_view to_string(Layout layout);

struct LayoutOptions {
  Layout layout = Layout::Uniform;
  std::size_t stations = 20;  ///< L
  double width = 3000.0;      ///< uniform: box size, m
  double height = 3000.0;
  double radius = 500.0;           ///< coverage radius R, m
  double isd = 800.0;              ///< hex: inter-site distance, m
  double jitter = 0.1;             ///< hex: site displacement, fraction of isd (uniform in a disk)
  double hole_probability = 0.05;  ///< hex: chance that a site is missing
};

/// A seeded random instance. Start and goal are covered points (rejection sampling inside the
/// stations' disks) at least half the layout's diagonal apart when such a pair is found
/// quickly; the instance may still be infeasible (start and goal in different components).
Scenario generate_instance(const LayoutOptions& options, std::uint64_t seed);

}  // namespace cellfly::core
