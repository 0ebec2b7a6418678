#include "sequence_tnlp.hpp"

#include <algorithm>
#include <vector>

namespace cellfly::verify::detail {

using Ipopt::Index;
using Ipopt::Number;

SequenceTnlp::SequenceTnlp(const SequenceChain& chain, std::vector<double> x0, double eps, double proximal)
    : chain_(chain), eps_(eps), proximal_(proximal), anchor_(x0), x_(std::move(x0)) {}

bool SequenceTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = chain_.variable_count();
  m = chain_.constraint_count();
  nnz_jac_g = chain_.jacobian_nonzeros();
  nnz_h_lag = chain_.hessian_nonzeros();
  index_style = TNLP::C_STYLE;
  return true;
}

bool SequenceTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  // Free variables; every constraint is |x - c|^2 - r^2 <= 0.
  std::fill(x_l, x_l + n, -2e19);
  std::fill(x_u, x_u + n, 2e19);
  std::fill(g_l, g_l + m, -2e19);
  std::fill(g_u, g_u + m, 0.0);
  return true;
}

bool SequenceTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                                      bool init_lambda, Number* lambda) {
  if (init_x) std::copy(x_.begin(), x_.begin() + n, x);
  if (init_z) {  // no variable bounds: their multipliers are zero
    std::fill(z_L, z_L + n, 0.0);
    std::fill(z_U, z_U + n, 0.0);
  }
  if (init_lambda) std::fill(lambda, lambda + m, 0.0);
  return true;
}

bool SequenceTnlp::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  obj_value = chain_.objective(x, eps_);
  if (proximal_ > 0.0) {
    double d2 = 0.0;
    for (Index i = 0; i < n; ++i) d2 += (x[i] - anchor_[i]) * (x[i] - anchor_[i]);
    obj_value += 0.5 * proximal_ * d2;
  }
  return true;
}

bool SequenceTnlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  chain_.gradient(x, eps_, grad_f);
  if (proximal_ > 0.0) {
    for (Index i = 0; i < n; ++i) grad_f[i] += proximal_ * (x[i] - anchor_[i]);
  }
  return true;
}

bool SequenceTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  chain_.constraints(x, g);
  return true;
}

bool SequenceTnlp::eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    chain_.jacobian_structure(iRow, jCol);
  } else {
    chain_.jacobian_values(x, values);
  }
  return true;
}

bool SequenceTnlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
                          Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    chain_.hessian_structure(iRow, jCol);
  } else {
    chain_.hessian_values(x, eps_, obj_factor, lambda, values);
    for (int v = 0; v < chain_.variable_count() / 2; ++v) {  // diagonal entries of each node block
      values[3 * v] += obj_factor * proximal_;
      values[3 * v + 2] += obj_factor * proximal_;
    }
  }
  return true;
}

void SequenceTnlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*,
                                     Index m, const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  x_.assign(x, x + n);
  lambda_.assign(lambda, lambda + m);
}

}  // namespace cellfly::verify::detail
