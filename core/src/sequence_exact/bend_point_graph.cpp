#include "cellfly/core/sequence_exact/bend_point_graph.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::sequence_exact {

namespace {

using geometry::Lens;

struct Node {
  Vec2 point;
  std::size_t lens;  // 0 = start, N = goal, else 1..N-1
};

class Graph {
 public:
  explicit Graph(const SequenceProblem& p) : p_(p), n_(p.disks.size()) {
    for (std::size_t k = 1; k < n_; ++k) lenses_.push_back({p.disks[k - 1], p.disks[k]});
    std::vector<Vec2> candidates{p.start, p.goal};
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = i + 1; j < n_; ++j) {
        const geometry::CircleIntersection x = geometry::intersect_circles(p.disks[i], p.disks[j]);
        for (int k = 0; k < x.count; ++k) candidates.push_back(x.points[static_cast<std::size_t>(k)]);
      }
    }
    nodes_.push_back({p.start, 0});
    for (std::size_t k = 1; k < n_; ++k) {
      for (const Vec2& c : candidates) {
        if (lenses_[k - 1].contains(c)) nodes_.push_back({c, k});
      }
    }
    nodes_.push_back({p.goal, n_});
  }

  [[nodiscard]] std::size_t size() const { return nodes_.size(); }

  // Parameters at which pq meets lenses from+1..to-1 in order (greedy earliest), or nothing.
  [[nodiscard]] std::optional<std::vector<double>> pass(const Vec2& p, const Vec2& q, std::size_t from,
                                                        std::size_t to) const {
    std::vector<double> at;
    double s = 0.0;
    for (std::size_t k = from + 1; k < to; ++k) {
      const auto in = lenses_[k - 1].clip(p, q);
      if (!in) return std::nullopt;
      s = std::max(s, in->lo);
      if (s > in->hi + 1e-12) return std::nullopt;
      at.push_back(std::min(s, 1.0));
    }
    return at;
  }

  BendPointPath solve() const {
    BendPointPath out;
    out.nodes = nodes_.size();
    const std::size_t v = nodes_.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(v, inf);
    std::vector<std::size_t> prev(v, v);
    dist[0] = 0.0;
    // Nodes are sorted by lens index; edges only go to larger indices.
    for (std::size_t a = 0; a < v; ++a) {
      if (dist[a] == inf) continue;
      const Node& na = nodes_[a];
      for (std::size_t b = a + 1; b < v; ++b) {
        const Node& nb = nodes_[b];
        if (nb.lens <= na.lens) continue;
        const double candidate = dist[a] + (nb.point - na.point).norm();
        if (candidate >= dist[b]) continue;
        if (!pass(na.point, nb.point, na.lens, nb.lens)) continue;
        dist[b] = candidate;
        prev[b] = a;
      }
    }
    if (dist[v - 1] == inf) return out;
    std::vector<std::size_t> chain;
    for (std::size_t x = v - 1; x != v; x = prev[x]) chain.push_back(x);
    std::reverse(chain.begin(), chain.end());
    out.found = true;
    out.points.assign(n_ + 1, p_.start);
    for (std::size_t c = 0; c < chain.size(); ++c) {
      const Node& node = nodes_[chain[c]];
      out.points[node.lens] = node.point;
      if (c + 1 == chain.size()) break;
      const Node& next = nodes_[chain[c + 1]];
      // Greedy earliest: a point stays where the previous one is when that is in its lens (zero-
      // length legs stay exactly zero), else where pq enters the lens on the true circles.
      const std::vector<double> at = *pass(node.point, next.point, node.lens, next.lens);
      for (std::size_t k = node.lens + 1; k < next.lens; ++k) {
        out.points[k] = node.point + at[k - node.lens - 1] * (next.point - node.point);
      }
    }
    out.points[n_] = p_.goal;
    out.length = polyline_length(out.points);
    return out;
  }

 private:
  const SequenceProblem& p_;
  std::size_t n_;
  std::vector<Lens> lenses_;
  std::vector<Node> nodes_;
};

}  // namespace

BendPointPath shortest_bend_point_path(const SequenceProblem& problem) {
  if (problem.disks.empty()) return {};
  return Graph(problem).solve();
}

}  // namespace cellfly::core::sequence_exact
