#include "cellfly/verify/sequence_chain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cellfly/geometry/lens.hpp"

namespace cellfly::verify {

namespace {

std::vector<int> identity_groups(std::size_t count) {
  std::vector<int> g(count);
  for (std::size_t i = 0; i < count; ++i) g[i] = static_cast<int>(i);
  return g;
}

void check_groups(const std::vector<int>& g, std::size_t count) {
  if (g.size() != count) throw std::invalid_argument("SequenceChain: group_of must have N+1 entries");
  if (g.front() != 0) throw std::invalid_argument("SequenceChain: group_of must start at 0");
  for (std::size_t i = 1; i < g.size(); ++i) {
    const int step = g[i] - g[i - 1];
    if (step != 0 && step != 1) throw std::invalid_argument("SequenceChain: group_of must step by 0 or 1");
  }
}

}  // namespace

SequenceChain::SequenceChain(const SequenceProblem& problem, const std::vector<int>* group_of) {
  const std::size_t n_disks = problem.disks.size();
  if (n_disks == 0) throw std::invalid_argument("SequenceChain: empty sequence");
  if (!problem.disks.front().contains(problem.start)) {
    throw std::invalid_argument("SequenceChain: the start lies outside the first disk of the sequence");
  }
  if (!problem.disks.back().contains(problem.goal)) {
    throw std::invalid_argument("SequenceChain: the goal lies outside the last disk of the sequence");
  }
  const std::size_t n_points = n_disks + 1;
  const int last_point = static_cast<int>(n_disks);

  // Scaling: lengths in units of the largest radius, about the centroid of the centres.
  scale_ = 0.0;
  Vec2 sum(0.0, 0.0);
  for (const core::Disk& d : problem.disks) {
    scale_ = std::max(scale_, d.radius);
    sum += d.center;
  }
  if (!(scale_ > 0.0)) scale_ = 1.0;
  origin_ = sum / static_cast<double>(n_disks);
  auto to_scaled = [&](const Vec2& u) { return Vec2((u - origin_) / scale_); };
  disks_.reserve(n_disks);
  for (const core::Disk& d : problem.disks) disks_.push_back({to_scaled(d.center), d.radius / scale_});

  // Lenses that are one point pin their handover point there.
  std::vector<char>& pinned = point_fixed_;
  pinned.assign(n_points, 0);
  std::vector<Vec2> pin_point(n_points, Vec2(0.0, 0.0));  // metres
  pinned.front() = 1;
  pin_point.front() = problem.start;
  pinned.back() = 1;
  pin_point.back() = problem.goal;
  for (std::size_t n = 1; n < n_disks; ++n) {
    const geometry::Lens lens{problem.disks[n - 1], problem.disks[n]};
    if (lens.empty()) {
      throw std::invalid_argument("SequenceChain: lens " + std::to_string(n) + " (disks " + std::to_string(n - 1) +
                                  " and " + std::to_string(n) + " of the sequence) is empty");
    }
    const geometry::CircleIntersection c = lens.corners();
    if (c.relation == geometry::CircleRelation::ExternalTangent) {
      pinned[n] = 1;
      pin_point[n] = c.points[0];
    }
  }

  point_fixed_at_.resize(n_points);
  for (std::size_t n = 0; n < n_points; ++n) point_fixed_at_[n] = to_scaled(pin_point[n]);

  if (group_of != nullptr) {
    check_groups(*group_of, n_points);
    group_of_ = *group_of;
  } else {
    group_of_ = identity_groups(n_points);
  }

  // Nodes, in path order.
  for (int first = 0; first <= last_point;) {
    int last = first;
    while (last < last_point && group_of_[last + 1] == group_of_[first]) ++last;
    Node node;
    node.first = first;
    node.last = last;
    if (first == 0) {
      node.fixed = true;
      node.point_m = problem.start;
    } else if (last == last_point) {
      node.fixed = true;
      node.point_m = problem.goal;
    } else {
      for (int n = first; n <= last; ++n) {
        if (pinned[n]) {
          node.fixed = true;
          node.point_m = pin_point[n];
          break;
        }
      }
    }
    node.point = to_scaled(node.point_m);
    node.first_constraint = static_cast<int>(constraint_disk_.size());
    if (!node.fixed) {
      node.var = free_nodes_++;
      free_node_index_.push_back(static_cast<int>(nodes_.size()));
      // Point n lies in disks n-1 and n (0-based), so the node's disks are one contiguous range.
      for (int j = first - 1; j <= last; ++j) {
        constraint_disk_.push_back(j);
        constraint_var_.push_back(node.var);
      }
    }
    node.constraint_end = static_cast<int>(constraint_disk_.size());
    nodes_.push_back(node);
    first = last + 1;
  }

  hessian_leg_offset_.assign(nodes_.size(), -1);
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    if (!nodes_[k].fixed && !nodes_[k - 1].fixed) {
      hessian_leg_offset_[k] = 3 * free_nodes_ + 4 * free_free_legs_;
      ++free_free_legs_;
    }
  }
}

double SequenceChain::objective(const double* x, double eps) const {
  double total = 0.0;
  const double eps2 = eps * eps;
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const Vec2 d = position(x, nodes_[k]) - position(x, nodes_[k - 1]);
    total += std::sqrt(d.squaredNorm() + eps2);
  }
  return total;
}

void SequenceChain::gradient(const double* x, double eps, double* grad) const {
  std::fill(grad, grad + variable_count(), 0.0);
  const double eps2 = eps * eps;
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const Node& a = nodes_[k - 1];
    const Node& b = nodes_[k];
    const Vec2 d = position(x, b) - position(x, a);
    const double phi = std::sqrt(d.squaredNorm() + eps2);
    if (phi == 0.0) continue;  // a vanished leg with eps = 0: 0 is a subgradient
    const Vec2 g = d / phi;
    if (!b.fixed) {
      grad[2 * b.var] += g.x();
      grad[2 * b.var + 1] += g.y();
    }
    if (!a.fixed) {
      grad[2 * a.var] -= g.x();
      grad[2 * a.var + 1] -= g.y();
    }
  }
}

void SequenceChain::constraints(const double* x, double* g) const {
  for (std::size_t i = 0; i < constraint_disk_.size(); ++i) {
    const core::Disk& d = disks_[constraint_disk_[i]];
    const int v = constraint_var_[i];
    const Vec2 p(x[2 * v], x[2 * v + 1]);
    g[i] = (p - d.center).squaredNorm() - d.radius * d.radius;
  }
}

void SequenceChain::constraint_distances(const double* x, double* g) const {
  for (std::size_t i = 0; i < constraint_disk_.size(); ++i) {
    const core::Disk& d = disks_[constraint_disk_[i]];
    const int v = constraint_var_[i];
    const Vec2 p(x[2 * v], x[2 * v + 1]);
    g[i] = (p - d.center).norm() - d.radius;
  }
}

void SequenceChain::jacobian_structure(int* rows, int* cols) const {
  for (std::size_t i = 0; i < constraint_disk_.size(); ++i) {
    const int v = constraint_var_[i];
    rows[2 * i] = static_cast<int>(i);
    cols[2 * i] = 2 * v;
    rows[2 * i + 1] = static_cast<int>(i);
    cols[2 * i + 1] = 2 * v + 1;
  }
}

void SequenceChain::jacobian_values(const double* x, double* values) const {
  for (std::size_t i = 0; i < constraint_disk_.size(); ++i) {
    const core::Disk& d = disks_[constraint_disk_[i]];
    const int v = constraint_var_[i];
    values[2 * i] = 2.0 * (x[2 * v] - d.center.x());
    values[2 * i + 1] = 2.0 * (x[2 * v + 1] - d.center.y());
  }
}

void SequenceChain::hessian_structure(int* rows, int* cols) const {
  for (int v = 0; v < free_nodes_; ++v) {
    rows[3 * v] = 2 * v;
    cols[3 * v] = 2 * v;
    rows[3 * v + 1] = 2 * v + 1;
    cols[3 * v + 1] = 2 * v;
    rows[3 * v + 2] = 2 * v + 1;
    cols[3 * v + 2] = 2 * v + 1;
  }
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const int at = hessian_leg_offset_[k];
    if (at < 0) continue;
    const int va = nodes_[k - 1].var;  // va < vb: the lower triangle holds rows of b
    const int vb = nodes_[k].var;
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) {
        rows[at + 2 * r + c] = 2 * vb + r;
        cols[at + 2 * r + c] = 2 * va + c;
      }
    }
  }
}

void SequenceChain::hessian_values(const double* x, double eps, double obj_factor, const double* lambda,
                                   double* values) const {
  std::fill(values, values + hessian_nonzeros(), 0.0);
  const double eps2 = eps * eps;
  // Hessian of sqrt(|d|^2 + eps^2) in d: (I - g g^T) / phi with g = d / phi.
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const Node& a = nodes_[k - 1];
    const Node& b = nodes_[k];
    const Vec2 d = position(x, b) - position(x, a);
    const double phi = std::sqrt(d.squaredNorm() + eps2);
    if (phi == 0.0) continue;
    const Vec2 g = d / phi;
    const double hxx = obj_factor * (1.0 - g.x() * g.x()) / phi;
    const double hxy = obj_factor * (-g.x() * g.y()) / phi;
    const double hyy = obj_factor * (1.0 - g.y() * g.y()) / phi;
    for (const Node* node : {&a, &b}) {
      if (node->fixed) continue;
      values[3 * node->var] += hxx;
      values[3 * node->var + 1] += hxy;
      values[3 * node->var + 2] += hyy;
    }
    const int at = hessian_leg_offset_[k];
    if (at >= 0) {  // d/dp_b d/dp_a of phi(p_b - p_a) = -Hessian
      values[at] -= hxx;
      values[at + 1] -= hxy;
      values[at + 2] -= hxy;
      values[at + 3] -= hyy;
    }
  }
  if (lambda != nullptr) {
    for (std::size_t i = 0; i < constraint_disk_.size(); ++i) {
      const int v = constraint_var_[i];
      values[3 * v] += 2.0 * lambda[i];
      values[3 * v + 2] += 2.0 * lambda[i];
    }
  }
}

std::vector<double> SequenceChain::variables_from(const std::vector<Vec2>* points) const {
  const std::size_t n_points = point_count();
  std::vector<Vec2> scaled(n_points, Vec2(0.0, 0.0));
  if (points != nullptr && points->size() == n_points) {
    for (std::size_t n = 0; n < n_points; ++n) scaled[n] = ((*points)[n] - origin_) / scale_;
  } else if (points != nullptr && points->size() + 2 == n_points) {
    for (std::size_t n = 1; n + 1 < n_points; ++n) scaled[n] = ((*points)[n - 1] - origin_) / scale_;
  } else if (points != nullptr) {
    throw std::invalid_argument("SequenceChain: a start path needs N-1 handover points or N+1 points");
  } else {
    for (std::size_t n = 1; n + 1 < n_points; ++n) {
      const geometry::Lens lens{disks_[n - 1], disks_[n]};
      const auto ends = lens.centre_line_ends(Vec2(1.0, 0.0));
      scaled[n] = 0.5 * (ends.on_a + ends.on_b);
    }
  }
  std::vector<double> x(static_cast<std::size_t>(variable_count()), 0.0);
  for (const Node& node : nodes_) {
    if (node.fixed) continue;
    Vec2 mean(0.0, 0.0);
    for (int n = node.first; n <= node.last; ++n) mean += scaled[n];
    mean /= static_cast<double>(node.last - node.first + 1);
    x[2 * node.var] = mean.x();
    x[2 * node.var + 1] = mean.y();
  }
  return x;
}

std::vector<Vec2> SequenceChain::points(const double* x) const {
  std::vector<Vec2> out(point_count());
  for (const Node& node : nodes_) {
    const Vec2 u = node.fixed ? node.point_m : Vec2(origin_ + scale_ * position(x, node));
    for (int n = node.first; n <= node.last; ++n) out[n] = u;
  }
  return out;
}

bool SequenceChain::in_lens(int n, const Vec2& p) const {
  if (n <= 0 || n >= static_cast<int>(point_count()) - 1) return true;  // start and goal have no lens
  return disks_[n - 1].contains(p) && disks_[n].contains(p);
}

std::vector<int> SequenceChain::coincident_groups(const double* x, double tol) const {
  std::vector<Vec2> scaled(point_count());
  for (const Node& node : nodes_) {
    for (int n = node.first; n <= node.last; ++n) scaled[n] = position(x, node);
  }
  std::vector<int> g(point_count(), 0);
  // The group being built, and the fixed point it holds if any.
  int group_first = 0;
  bool group_fixed = point_fixed_[0] != 0;
  Vec2 group_point = point_fixed_at_[0];
  for (std::size_t n = 1; n < g.size(); ++n) {
    const int i = static_cast<int>(n);
    bool same = group_of_[n] == group_of_[n - 1] || (scaled[n] - scaled[n - 1]).norm() <= tol;
    if (same && !(group_of_[n] == group_of_[n - 1])) {
      // A merge into a fixed point must keep every merged handover in its lens.
      if (point_fixed_[n]) {
        if (group_fixed && (point_fixed_at_[n] - group_point).norm() > tol) same = false;
        for (int j = group_first; same && j < i; ++j) same = in_lens(j, point_fixed_at_[n]);
      } else if (group_fixed) {
        same = in_lens(i, group_point);
      }
    }
    if (same) {
      g[n] = g[n - 1];
      if (point_fixed_[n] && !group_fixed) {
        group_fixed = true;
        group_point = point_fixed_at_[n];
      }
    } else {
      g[n] = g[n - 1] + 1;
      group_first = i;
      group_fixed = point_fixed_[n] != 0;
      group_point = point_fixed_at_[n];
    }
  }
  return g;
}

std::vector<Vec2> SequenceChain::leg_multipliers(const double* x, double eps) const {
  std::vector<Vec2> y(point_count() - 1, Vec2(0.0, 0.0));
  const double eps2 = eps * eps;
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const Vec2 d = position(x, nodes_[k]) - position(x, nodes_[k - 1]);
    const double phi = std::sqrt(d.squaredNorm() + eps2);
    // The chain leg from node k-1 to node k carries original leg n = nodes_[k].first.
    if (phi > 0.0) y[nodes_[k].first - 1] = d / phi;
  }
  return y;
}

std::vector<Vec2> SequenceChain::exact_multipliers(const double* x, const std::vector<double>& lambda) const {
  const std::size_t n_legs = point_count() - 1;
  std::vector<Vec2> y(n_legs, Vec2(0.0, 0.0));
  auto unit = [](const Vec2& d) { return d.norm() > 0.0 ? Vec2(d.normalized()) : Vec2(0.0, 0.0); };
  // Legs between nodes: unit directions.
  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    y[nodes_[k].first - 1] = unit(position(x, nodes_[k]) - position(x, nodes_[k - 1]));
  }
  auto nearest_to_origin = [](const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
    return Vec2(a + s * ab);
  };
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Node& node = nodes_[k];
    if (node.last == node.first) continue;
    const bool has_in = k > 0;
    const bool has_out = k + 1 < nodes_.size();
    const Vec2 y_in = has_in ? y[node.first - 1] : Vec2(0.0, 0.0);
    const Vec2 y_out = has_out ? y[node.last] : y_in;
    if (node.fixed) {
      // Start or goal: no lens term binds the inner legs, copy the free side. A tangency
      // point has no multipliers here: interpolate (dual_bound_from_path repairs it).
      const bool holds_start = node.first == 0;
      const bool holds_goal = node.last == static_cast<int>(point_count()) - 1;
      for (int n = node.first + 1; n <= node.last; ++n) {
        const double s = static_cast<double>(n - node.first) / static_cast<double>(node.last - node.first + 1);
        y[n - 1] = holds_start ? y_out : holds_goal ? y_in : Vec2((1.0 - s) * y_in + s * y_out);
      }
      continue;
    }
    if (lambda.size() != constraint_disk_.size()) continue;
    const Vec2 p = position(x, node);
    // Y_0 = y_in, then add each disk's 2 lambda (p - c) in path order (disks first-1 .. last).
    std::vector<Vec2> chain_of_y;
    chain_of_y.push_back(y_in);
    for (int i = node.first_constraint; i < node.constraint_end; ++i) {
      const double l = std::max(0.0, lambda[i]);
      chain_of_y.push_back(chain_of_y.back() + 2.0 * l * (p - disks_[constraint_disk_[i]].center));
    }
    // Inner leg n (u_{n-1} -> u_n, first < n <= last) lies between lens n-1 and lens n: after disk
    // n-2 is fully added and before disk n is, i.e. on the segment [Y_{n-first}, Y_{n-first+1}].
    for (int n = node.first + 1; n <= node.last; ++n) {
      const std::size_t i = static_cast<std::size_t>(n - node.first);
      y[n - 1] = nearest_to_origin(chain_of_y[i], chain_of_y[i + 1]);
    }
  }
  return y;
}

}  // namespace cellfly::verify
