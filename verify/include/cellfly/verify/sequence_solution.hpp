#pragma once

#include <string>
#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// An exact solver's answer to P3(B) for one sequence.
struct SequenceSolution {
  std::string solver;        ///< "ipopt", "nlopt-slsqp", ...
  bool success = false;      ///< the solver reports convergence
  std::string status;        ///< the solver's own status name
  std::vector<Vec2> points;  ///< u_0..u_N
  double length = 0.0;
  long iterations = 0;
  double kkt_error = 0.0;    ///< solver-reported optimality error, where it has one
  double wall_time_s = 0.0;
};

/// |a - b| / max(|a|, |b|, 1e-300): the agreement measure used across the layer.
double relative_difference(double a, double b);

}  // namespace cellfly::verify
