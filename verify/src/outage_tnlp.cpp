#include "outage_tnlp.hpp"

#include <algorithm>
#include <vector>

namespace cellfly::verify::detail {

using Ipopt::Index;
using Ipopt::Number;

OutageTnlp::OutageTnlp(const OutageChain& chain, std::vector<double> x0, double eps)
    : chain_(chain), eps_(eps), x_(std::move(x0)) {}

bool OutageTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = chain_.variable_count();
  m = chain_.constraint_count();
  nnz_jac_g = n * m;
  nnz_h_lag = n * (n + 1) / 2;
  index_style = TNLP::C_STYLE;
  return true;
}

bool OutageTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  std::fill(x_l, x_l + n, -2e19);
  std::fill(x_u, x_u + n, 2e19);
  std::fill(g_l, g_l + m, -2e19);
  std::fill(g_u, g_u + m, 0.0);
  return true;
}

bool OutageTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                                    bool init_lambda, Number* lambda) {
  if (init_x) std::copy(x_.begin(), x_.begin() + n, x);
  if (init_z) {
    std::fill(z_L, z_L + n, 0.0);
    std::fill(z_U, z_U + n, 0.0);
  }
  if (init_lambda) std::fill(lambda, lambda + m, 0.0);
  return true;
}

bool OutageTnlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  obj_value = chain_.objective(x, eps_);
  return true;
}

bool OutageTnlp::eval_grad_f(Index, const Number* x, bool, Number* grad_f) {
  chain_.gradient(x, eps_, grad_f);
  return true;
}

bool OutageTnlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  chain_.constraints(x, eps_, g);
  return true;
}

bool OutageTnlp::eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    for (Index r = 0; r < m; ++r) {
      for (Index c = 0; c < n; ++c) {
        iRow[r * n + c] = r;
        jCol[r * n + c] = c;
      }
    }
  } else {
    chain_.jacobian(x, eps_, values);
  }
  return true;
}

bool OutageTnlp::eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
                        Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        iRow[k] = i;
        jCol[k] = j;
      }
    }
  } else {
    chain_.hessian(x, eps_, obj_factor, lambda, values);
  }
  return true;
}

void OutageTnlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                                   const Number*, const Number*, Number, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  x_.assign(x, x + n);
}

}  // namespace cellfly::verify::detail
