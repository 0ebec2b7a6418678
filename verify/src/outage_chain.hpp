#pragma once

#include <vector>

#include "cellfly/core/outage/outage_problem.hpp"

namespace cellfly::verify::detail {

using core::Vec2;

/// The outage sequence problem PO(B) (docs/math.md section 11) as a smooth NLP, the form the
/// Ipopt and NLopt cross-checks both work on (docs/outage.md, "Verification").
///
/// The points x_0..x_M (M = 2N - 1) are partitioned into consecutive groups ("nodes") sharing
/// one position: by default every point is its own node; a merged partition is the polish of
/// an answer whose legs vanish. The node holding x_0 (x_M) is fixed at the start (goal); a free
/// node is two variables, constrained to the disk of every point it holds. Legs join
/// consecutive nodes; leg j (x_{j-1} -> x_j) is an outage leg when j is even.
///
/// Coordinates are scaled, x = (p - start) / scale with scale the largest radius. Objective:
/// sum over legs of sqrt(|d|^2 + eps^2) (eps > 0 makes it smooth where a leg vanishes).
/// Constraints, all `<= 0`: |x - c|^2 - r^2 per (node, disk); |d|^2 - D^2 per outage leg
/// (when D is finite); sum over outage legs of sqrt(|d|^2 + eps^2) - B (when B is finite),
/// which is at least the true total, so a point meeting it meets the true limit.
class OutageChain {
 public:
  /// `group_of` (size M + 1, from 0, each step +0 or +1) merges points; null = none. Throws
  /// std::invalid_argument for fewer than two disks or the start outside the first disk.
  explicit OutageChain(const core::outage::OutageSequenceProblem& problem, const std::vector<int>* group_of = nullptr);

  [[nodiscard]] int variable_count() const { return 2 * free_nodes_; }
  [[nodiscard]] int constraint_count() const { return static_cast<int>(rows_.size()); }
  [[nodiscard]] double scale() const { return scale_; }
  [[nodiscard]] const std::vector<int>& groups() const { return group_of_; }

  [[nodiscard]] double objective(const double* x, double eps) const;
  void gradient(const double* x, double eps, double* grad) const;
  void constraints(const double* x, double eps, double* g) const;
  /// Dense row-major constraint_count() x variable_count() Jacobian.
  void jacobian(const double* x, double eps, double* values) const;
  /// Dense lower triangle (row i, columns 0..i, row by row) of obj_factor * f + sum lambda_r g_r.
  void hessian(const double* x, double eps, double obj_factor, const double* lambda, double* values) const;

  /// Variables from x_0..x_M (a node takes the mean of its points); without points, u_k the
  /// point of disk k nearest to the centre of disk k + 1 and v_k the reverse.
  [[nodiscard]] std::vector<double> variables_from(const std::vector<Vec2>* points) const;
  /// x_0..x_M in metres.
  [[nodiscard]] std::vector<Vec2> points(const double* x) const;
  /// The partition merging consecutive points whose leg is shorter than tol (scaled units),
  /// never a point into a fixed node whose position lies outside the point's disk.
  [[nodiscard]] std::vector<int> coincident_groups(const double* x, double tol) const;

 private:
  enum class RowKind { Disk, Piece, Total };
  struct Row {
    RowKind kind;
    int node = -1;  ///< Disk: the node; Piece: the leg
    Vec2 centre{0.0, 0.0};
    double radius = 0.0;
  };
  struct Node {
    bool fixed = false;
    Vec2 point{0.0, 0.0};  ///< scaled, when fixed
    int var = -1;
  };
  struct Leg {
    int from = 0;  ///< node indices
    int to = 0;
    bool outage = false;
  };

  [[nodiscard]] Vec2 position(const double* x, int node) const {
    const Node& n = nodes_[node];
    return n.fixed ? n.point : Vec2(x[2 * n.var], x[2 * n.var + 1]);
  }
  [[nodiscard]] Vec2 leg_vector(const double* x, const Leg& leg) const {
    return position(x, leg.to) - position(x, leg.from);
  }

  core::outage::OutageSequenceProblem problem_;
  std::vector<int> group_of_;
  std::vector<Node> nodes_;
  std::vector<Leg> legs_;
  std::vector<Row> rows_;
  Vec2 origin_{0.0, 0.0};
  double scale_ = 1.0;
  int free_nodes_ = 0;
};

}  // namespace cellfly::verify::detail
