#include "cellfly/verify/nlp_solvers.hpp"

#include "cellfly/verify/ipopt_sequence_solver.hpp"
#include "cellfly/verify/nlopt_sequence_solver.hpp"

namespace cellfly::verify {

void append_nlp_solvers(std::vector<NamedSolver>& solvers) {
  solvers.push_back({"ipopt", [](const SequenceProblem& p, const std::vector<Vec2>& warm) {
                       return solve_with_ipopt(p, warm.empty() ? nullptr : &warm);
                     }});
  solvers.push_back({"nlopt-slsqp", [](const SequenceProblem& p, const std::vector<Vec2>& warm) {
                       NloptSettings s;
                       s.algorithm = NloptAlgorithm::Slsqp;
                       return solve_with_nlopt(p, warm.empty() ? nullptr : &warm, s);
                     }});
}

}  // namespace cellfly::verify
