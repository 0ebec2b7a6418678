#include "cellfly/verify/nlp_solvers.hpp"

namespace cellfly::verify {

// Ipopt and NLopt join the list as they are wired in (ipopt_sequence_solver.hpp,
// nlopt_sequence_solver.hpp).
void append_nlp_solvers(std::vector<NamedSolver>& /*solvers*/) {}

}  // namespace cellfly::verify
