#pragma once

#include <vector>

#include "cellfly/verify/verifier.hpp"

namespace cellfly::verify {

/// Appends the NLP solvers (Ipopt, NLopt) to the verifier's list.
void append_nlp_solvers(std::vector<NamedSolver>& solvers);

}  // namespace cellfly::verify
