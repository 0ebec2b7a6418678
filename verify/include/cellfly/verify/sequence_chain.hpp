#pragma once

#include <vector>

#include "cellfly/core/sequence_problem.hpp"

namespace cellfly::verify {

using core::SequenceProblem;
using core::Vec2;

/// P3(B) as a smooth NLP, the form both exact solvers work on (docs/verification.md).
///
/// The points u_0..u_N are partitioned into consecutive groups ("nodes") that share one
/// position. A node is fixed when it holds u_0 (the start), u_N (the goal) or the handover
/// point of a lens that is a single point (externally tangent disks); otherwise its position
/// is two variables, constrained to every disk of every lens it holds. By default every point
/// is its own node; a merged partition is the polish of a solution whose legs vanish.
///
/// Coordinates are scaled: x = (u - origin) / scale, scale = the largest radius, so every
/// quantity the solvers see is of order one. The objective is the smoothed length
/// sum_k sqrt(|p_k - p_{k-1}|^2 + eps^2) over consecutive nodes (eps in scaled units; eps = 0
/// is the true length, smooth wherever no leg between nodes vanishes). Constraints are
/// |x - c|^2 - r^2 <= 0 per (node, disk).
class SequenceChain {
 public:
  /// `group_of` (size N+1, starting at 0, each step +0 or +1) merges points; null = none.
  /// Throws std::invalid_argument for an empty sequence, an empty lens, or a start (goal)
  /// outside the first (last) disk.
  explicit SequenceChain(const SequenceProblem& problem, const std::vector<int>* group_of = nullptr);

  [[nodiscard]] int variable_count() const { return 2 * free_nodes_; }
  [[nodiscard]] int constraint_count() const { return static_cast<int>(constraint_disk_.size()); }
  [[nodiscard]] int jacobian_nonzeros() const { return 2 * constraint_count(); }
  [[nodiscard]] int hessian_nonzeros() const { return 3 * free_nodes_ + 4 * free_free_legs_; }
  [[nodiscard]] double scale() const { return scale_; }
  [[nodiscard]] std::size_t point_count() const { return group_of_.size(); }  ///< N + 1
  [[nodiscard]] const std::vector<int>& groups() const { return group_of_; }

  /// Smoothed length in scaled units.
  [[nodiscard]] double objective(const double* x, double eps) const;
  void gradient(const double* x, double eps, double* grad) const;
  /// |x - c|^2 - r^2 per constraint (feasible: <= 0).
  void constraints(const double* x, double* g) const;
  /// |x - c| - r per constraint: the same set, better conditioned for derivative-free solvers.
  void constraint_distances(const double* x, double* g) const;
  /// Constraint i depends on variables jacobian rows/cols: (i, 2v) and (i, 2v+1).
  void jacobian_structure(int* rows, int* cols) const;
  void jacobian_values(const double* x, double* values) const;
  /// Lower triangle of the Lagrangian's Hessian obj_factor * f + sum lambda_i g_i.
  void hessian_structure(int* rows, int* cols) const;
  void hessian_values(const double* x, double eps, double obj_factor, const double* lambda, double* values) const;

  /// Variables from points: u_0..u_N (size N+1) or the handovers u_1..u_{N-1} (size N-1);
  /// a node takes the mean of its points. Without points: the middle of each lens's chord on
  /// the line of centres.
  [[nodiscard]] std::vector<double> variables_from(const std::vector<Vec2>* points) const;
  /// u_0..u_N in metres.
  [[nodiscard]] std::vector<Vec2> points(const double* x) const;
  /// The partition that merges consecutive points closer than tol (scaled units), kept
  /// coarser than or equal to this chain's own. A point is merged into a fixed one (start,
  /// goal, tangency point) only if that point lies in its lens.
  [[nodiscard]] std::vector<int> coincident_groups(const double* x, double tol) const;
  /// Per leg n = 1..N of the original path (u_{n-1} -> u_n): d / sqrt(|d|^2 + eps^2) of the
  /// chain leg that carries it, or (0, 0) for a leg inside a node. At a KKT point of the
  /// smoothed problem these are dual-feasible multipliers y_n (|y_n| < 1) of docs/math.md section 5 "Dual
  /// lower bound".
  [[nodiscard]] std::vector<Vec2> leg_multipliers(const double* x, double eps) const;
  /// y_1..y_N for an exact (eps = 0) KKT point x with disk multipliers `lambda` (>= 0): unit
  /// leg directions between nodes; inside a merged node the legs' y follow from splitting
  /// y_out - y_in = sum_k 2 lambda_k (p - c_k) between the node's lenses in path order, each y
  /// taken nearest to the origin on its segment (so |y| <= 1 whenever that is possible with
  /// these multipliers). At a start (goal) node inner legs copy the outgoing (incoming) y.
  [[nodiscard]] std::vector<Vec2> exact_multipliers(const double* x, const std::vector<double>& lambda) const;

 private:
  struct Node {
    int first = 0;  ///< first and last point index held
    int last = 0;
    bool fixed = false;
    Vec2 point{0.0, 0.0};    ///< scaled position when fixed
    Vec2 point_m{0.0, 0.0};  ///< the same in metres, exact (start, goal, tangency point)
    int var = -1;            ///< index of the node among free nodes
    int first_constraint = 0;
    int constraint_end = 0;
  };

  [[nodiscard]] Vec2 position(const double* x, const Node& node) const {
    return node.fixed ? node.point : Vec2(x[2 * node.var], x[2 * node.var + 1]);
  }

  [[nodiscard]] bool in_lens(int n, const Vec2& p) const;  ///< scaled p in lens n (with tolerance)

  std::vector<int> group_of_;
  std::vector<char> point_fixed_;     ///< per point: start, goal or a tangency point
  std::vector<Vec2> point_fixed_at_;  ///< scaled position of those
  std::vector<Node> nodes_;
  std::vector<core::Disk> disks_;        ///< scaled
  std::vector<int> constraint_disk_;     ///< disk index per constraint
  std::vector<int> constraint_var_;      ///< free-node index per constraint
  std::vector<int> free_node_index_;     ///< node index of each free node
  std::vector<int> hessian_leg_offset_;  ///< per node k >= 1: first Hessian entry of leg (k-1, k), or -1
  Vec2 origin_{0.0, 0.0};
  double scale_ = 1.0;
  int free_nodes_ = 0;
  int free_free_legs_ = 0;
};

}  // namespace cellfly::verify
