#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cellfly/core/paper/sequence_search.hpp"
#include "cellfly/core/planner.hpp"

namespace cellfly::core {

/// Options every method may read; each ignores what it does not use.
struct MethodOptions {
  double tolerance = 1e-12;            ///< relative stopping tolerance of iterations
  long max_iterations = 10000;         ///< cap on sweeps per sequence
  bool branch_and_bound = true;        ///< paper: prune partial sequences by a lower bound
  bool optimum_floor = true;           ///< paper: bound sequences below by the union's optimum
  std::size_t max_sequences = 200000;  ///< paper: cap on sequences evaluated
  std::size_t max_expansions = 2000000;///< paper: cap on partial sequences expanded
  int quantisation = 8;                ///< method2: points per lens (Q)
  /// global: "auto" (one query over the navigation mesh, several by GlobalOptions' automatic
  /// choice), "intervals" or "corners" (that search for every plan)
  std::string global_search = "auto";
};

struct MethodInfo {
  std::string name;
  std::string description;
};

/// The methods known by name, in a fixed order.
std::vector<MethodInfo> method_list();

/// The paper method's search settings from the common options.
paper::SequenceSearchOptions paper_search_options(const MethodOptions& options);

/// A planner by name; throws std::invalid_argument naming the known methods otherwise.
std::unique_ptr<Planner> make_planner(std::string_view name, const MethodOptions& options = {});

}  // namespace cellfly::core
