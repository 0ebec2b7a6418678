#include "outage_chain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cellfly::verify::detail {

namespace {

// sqrt(|d|^2 + eps^2): the smoothed length of a leg.
double smoothed(const Vec2& d, double eps) { return std::sqrt(d.squaredNorm() + eps * eps); }

}  // namespace

OutageChain::OutageChain(const core::outage::OutageSequenceProblem& problem, const std::vector<int>* group_of)
    : problem_(problem), origin_(problem.start) {
  const std::size_t n = problem.disks.size();
  if (n < 2) throw std::invalid_argument("outage chain: fewer than two disks");
  if (!problem.disks.front().contains(problem.start)) {
    throw std::invalid_argument("outage chain: the start is outside the first disk");
  }
  const std::size_t m = 2 * n - 1;  // the last point index
  if (group_of != nullptr) {
    if (group_of->size() != m + 1) throw std::invalid_argument("outage chain: a partition of the wrong size");
    group_of_ = *group_of;
  } else {
    group_of_.resize(m + 1);
    for (std::size_t i = 0; i <= m; ++i) group_of_[i] = static_cast<int>(i);
  }
  scale_ = 0.0;
  for (const core::Disk& d : problem.disks) scale_ = std::max(scale_, d.radius);
  if (!(scale_ > 0.0)) scale_ = 1.0;

  nodes_.resize(static_cast<std::size_t>(group_of_.back()) + 1);
  nodes_[static_cast<std::size_t>(group_of_.front())] = {true, Vec2(0.0, 0.0), -1};
  nodes_[static_cast<std::size_t>(group_of_.back())] = {true, (problem.goal - origin_) / scale_, -1};
  for (Node& node : nodes_) {
    if (!node.fixed) node.var = free_nodes_++;
  }
  // Disk rows: one per (free node, disk), in point order.
  for (std::size_t i = 1; i < m; ++i) {
    const int node = group_of_[i];
    if (nodes_[static_cast<std::size_t>(node)].fixed) continue;
    const core::Disk& disk = problem.disks[i / 2];
    const Vec2 centre = (disk.center - origin_) / scale_;
    const bool duplicate = std::any_of(rows_.begin(), rows_.end(), [&](const Row& r) {
      return r.node == node && r.centre == centre && r.radius == disk.radius / scale_;
    });
    if (!duplicate) rows_.push_back({RowKind::Disk, node, centre, disk.radius / scale_});
  }
  for (std::size_t j = 1; j <= m; ++j) {
    if (group_of_[j - 1] != group_of_[j]) legs_.push_back({group_of_[j - 1], group_of_[j], j % 2 == 0});
  }
  bool any_outage = false;
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    if (!legs_[l].outage) continue;
    any_outage = true;
    if (std::isfinite(problem.limits.max_piece)) rows_.push_back({RowKind::Piece, static_cast<int>(l)});
  }
  if (any_outage && std::isfinite(problem.limits.total)) rows_.push_back({RowKind::Total});
}

double OutageChain::objective(const double* x, double eps) const {
  double f = 0.0;
  for (const Leg& leg : legs_) f += smoothed(leg_vector(x, leg), eps);
  return f;
}

void OutageChain::gradient(const double* x, double eps, double* grad) const {
  std::fill(grad, grad + variable_count(), 0.0);
  for (const Leg& leg : legs_) {
    const Vec2 d = leg_vector(x, leg);
    const double s = smoothed(d, eps);
    if (s == 0.0) continue;
    const Vec2 g = d / s;
    if (const Node& b = nodes_[static_cast<std::size_t>(leg.to)]; !b.fixed) {
      grad[2 * b.var] += g.x();
      grad[2 * b.var + 1] += g.y();
    }
    if (const Node& a = nodes_[static_cast<std::size_t>(leg.from)]; !a.fixed) {
      grad[2 * a.var] -= g.x();
      grad[2 * a.var + 1] -= g.y();
    }
  }
}

void OutageChain::constraints(const double* x, double eps, double* g) const {
  const double piece = problem_.limits.max_piece / scale_;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    switch (row.kind) {
      case RowKind::Disk: g[r] = (position(x, row.node) - row.centre).squaredNorm() - row.radius * row.radius; break;
      case RowKind::Piece:
        g[r] = leg_vector(x, legs_[static_cast<std::size_t>(row.node)]).squaredNorm() - piece * piece;
        break;
      case RowKind::Total: {
        double total = 0.0;
        for (const Leg& leg : legs_) total += leg.outage ? smoothed(leg_vector(x, leg), eps) : 0.0;
        g[r] = total - problem_.limits.total / scale_;
        break;
      }
    }
  }
}

void OutageChain::jacobian(const double* x, double eps, double* values) const {
  const std::size_t n = static_cast<std::size_t>(variable_count());
  std::fill(values, values + rows_.size() * n, 0.0);
  auto add = [&](std::size_t r, int node, const Vec2& v) {
    const Node& nd = nodes_[static_cast<std::size_t>(node)];
    if (nd.fixed) return;
    values[r * n + 2 * static_cast<std::size_t>(nd.var)] += v.x();
    values[r * n + 2 * static_cast<std::size_t>(nd.var) + 1] += v.y();
  };
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    if (row.kind == RowKind::Disk) {
      add(r, row.node, 2.0 * (position(x, row.node) - row.centre));
    } else if (row.kind == RowKind::Piece) {
      const Leg& leg = legs_[static_cast<std::size_t>(row.node)];
      const Vec2 d = leg_vector(x, leg);
      add(r, leg.to, 2.0 * d);
      add(r, leg.from, -2.0 * d);
    } else {
      for (const Leg& leg : legs_) {
        if (!leg.outage) continue;
        const Vec2 d = leg_vector(x, leg);
        const double s = smoothed(d, eps);
        if (s == 0.0) continue;
        add(r, leg.to, d / s);
        add(r, leg.from, -d / s);
      }
    }
  }
}

void OutageChain::hessian(const double* x, double eps, double obj_factor, const double* lambda, double* values) const {
  const std::size_t n = static_cast<std::size_t>(variable_count());
  std::fill(values, values + n * (n + 1) / 2, 0.0);
  auto at = [&](std::size_t i, std::size_t j) -> double& {
    if (i < j) std::swap(i, j);
    return values[i * (i + 1) / 2 + j];
  };
  // w * the Hessian of a function of d = p_to - p_from with second derivative h (2 x 2, symmetric).
  auto add_leg = [&](const Leg& leg, const double h[2][2], double w) {
    const Node& a = nodes_[static_cast<std::size_t>(leg.from)];
    const Node& b = nodes_[static_cast<std::size_t>(leg.to)];
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c <= r; ++c) {
        if (!a.fixed) at(2 * a.var + r, 2 * a.var + c) += w * h[r][c];
        if (!b.fixed) at(2 * b.var + r, 2 * b.var + c) += w * h[r][c];
      }
      if (a.fixed || b.fixed) continue;
      for (int c = 0; c < 2; ++c) at(2 * b.var + r, 2 * a.var + c) -= w * h[r][c];
    }
  };
  auto add_smoothed = [&](const Leg& leg, double w) {
    const Vec2 d = leg_vector(x, leg);
    const double s = smoothed(d, eps);
    if (s == 0.0 || w == 0.0) return;
    const double h[2][2] = {{(1.0 - d.x() * d.x() / (s * s)) / s, -d.x() * d.y() / (s * s * s)},
                            {-d.x() * d.y() / (s * s * s), (1.0 - d.y() * d.y() / (s * s)) / s}};
    add_leg(leg, h, w);
  };
  for (const Leg& leg : legs_) add_smoothed(leg, obj_factor);
  const double two[2][2] = {{2.0, 0.0}, {0.0, 2.0}};
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    if (row.kind == RowKind::Disk) {
      const Node& nd = nodes_[static_cast<std::size_t>(row.node)];
      at(2 * nd.var, 2 * nd.var) += 2.0 * lambda[r];
      at(2 * nd.var + 1, 2 * nd.var + 1) += 2.0 * lambda[r];
    } else if (row.kind == RowKind::Piece) {
      add_leg(legs_[static_cast<std::size_t>(row.node)], two, lambda[r]);
    } else {
      for (const Leg& leg : legs_) {
        if (leg.outage) add_smoothed(leg, lambda[r]);
      }
    }
  }
}

std::vector<double> OutageChain::variables_from(const std::vector<Vec2>* points) const {
  const std::size_t m = group_of_.size() - 1;
  std::vector<Vec2> p;
  if (points != nullptr && points->size() == m + 1) {
    p = *points;
  } else {
    p.assign(m + 1, problem_.start);
    p.back() = problem_.goal;
    for (std::size_t k = 1; k < problem_.disks.size(); ++k) {
      const core::Disk& a = problem_.disks[k - 1];
      const core::Disk& b = problem_.disks[k];
      const Vec2 between = b.center - a.center;
      const double dist = between.norm();
      const Vec2 e = dist > 0.0 ? Vec2(between / dist) : Vec2(1.0, 0.0);
      if (dist < a.radius + b.radius) {  // the middle of the lens on the line of centres
        const double lo = std::max(-a.radius, dist - b.radius);
        const double hi = std::min(a.radius, dist + b.radius);
        p[2 * k - 1] = p[2 * k] = a.center + 0.5 * (lo + hi) * e;
      } else {
        p[2 * k - 1] = a.center + a.radius * e;
        p[2 * k] = b.center - b.radius * e;
      }
    }
  }
  std::vector<double> x(static_cast<std::size_t>(variable_count()), 0.0);
  std::vector<int> count(nodes_.size(), 0);
  for (std::size_t i = 0; i <= m; ++i) {
    const Node& nd = nodes_[static_cast<std::size_t>(group_of_[i])];
    if (nd.fixed) continue;
    const Vec2 s = (p[i] - origin_) / scale_;
    x[2 * nd.var] += s.x();
    x[2 * nd.var + 1] += s.y();
    ++count[static_cast<std::size_t>(group_of_[i])];
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (nodes_[k].fixed || count[k] == 0) continue;
    x[2 * nodes_[k].var] /= count[k];
    x[2 * nodes_[k].var + 1] /= count[k];
  }
  return x;
}

std::vector<Vec2> OutageChain::points(const double* x) const {
  std::vector<Vec2> p(group_of_.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = origin_ + scale_ * position(x, group_of_[i]);
  p.front() = problem_.start;
  p.back() = problem_.goal;
  return p;
}

std::vector<int> OutageChain::coincident_groups(const double* x, double tol) const {
  const std::size_t m = group_of_.size() - 1;
  const int start_group = group_of_.front();
  const int goal_group = group_of_.back();
  std::vector<int> merged(m + 1, 0);
  for (std::size_t j = 1; j <= m; ++j) {
    const int a = group_of_[j - 1];
    const int b = group_of_[j];
    bool same = a == b;
    if (!same && a != start_group && b != goal_group) {
      same = (position(x, b) - position(x, a)).norm() < tol;
    }
    merged[j] = merged[j - 1] + (same ? 0 : 1);
  }
  return merged;
}

}  // namespace cellfly::verify::detail
