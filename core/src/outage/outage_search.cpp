#include "cellfly/core/outage/outage_search.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

#include "cellfly/core/paper/prefix_bound.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::outage {

namespace {

constexpr double kPruneMargin = 1e-9;

double gap(const Disk& a, const Disk& b) {
  if (geometry::disks_overlap(a, b)) return 0.0;
  return std::max(0.0, (a.center - b.center).norm() - a.radius - b.radius);
}

struct Partial {
  std::vector<int> sequence;
  double gaps = 0.0;  // sum of the gaps between consecutive disks
  double bound = 0.0;
};

struct ByBound {
  bool operator()(const Partial& a, const Partial& b) const { return a.bound > b.bound; }
};

class Search {
 public:
  Search(const Scenario& sc, const OutageSearchOptions& o)
      : sc_(sc), o_(o), graph_(outage_graph(sc, o.limits)), in_sequence_(sc.stations.size(), 0) {}

  OutageSearchResult run() {
    for (std::size_t i = 0; i < sc_.stations.size(); ++i) {
      if (sc_.disk(i).contains(sc_.start)) consider({{static_cast<int>(i)}, 0.0, 0.0});
    }
    while (!open_.empty()) {
      Partial p = open_.top();
      open_.pop();
      if (o_.branch_and_bound && cannot_beat_best(p.bound)) {
        drop(p.bound);
        continue;
      }
      for (int s : p.sequence) in_sequence_[static_cast<std::size_t>(s)] = 1;
      for (int j : graph_[static_cast<std::size_t>(p.sequence.back())]) {
        if (in_sequence_[static_cast<std::size_t>(j)]) continue;
        Partial child{
            p.sequence,
            p.gaps + gap(sc_.disk(static_cast<std::size_t>(p.sequence.back())), sc_.disk(static_cast<std::size_t>(j))),
            p.bound};
        if (child.gaps > o_.limits.total) continue;
        child.sequence.push_back(j);
        consider(std::move(child));
      }
      for (int s : p.sequence) in_sequence_[static_cast<std::size_t>(s)] = 0;
    }
    return std::move(result_);
  }

 private:
  [[nodiscard]] double best_length() const {
    return result_.found ? result_.best.length : std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] bool cannot_beat_best(double bound) const { return bound >= best_length() * (1.0 - kPruneMargin); }
  void drop(double bound) {
    ++result_.pruned;
    result_.pruned_bound = std::min(result_.pruned_bound, bound);
  }

  // Bounds a new partial sequence, solves it when it is complete, and queues it.
  void consider(Partial p) {
    if (++result_.expansions > static_cast<long>(o_.max_expansions)) {
      throw LimitError("outage: more than " + std::to_string(o_.max_expansions) +
                       " partial sequences (raise --max-expansions)");
    }
    const OutageSequenceProblem problem = make_outage_problem(sc_, p.sequence, o_.limits);
    const bool complete = problem.disks.back().contains(sc_.goal);
    if (complete) {
      if (static_cast<long>(o_.max_sequences) <= result_.evaluated) {
        throw LimitError("outage: more than " + std::to_string(o_.max_sequences) +
                         " sequences (raise --max-sequences)");
      }
      ++result_.evaluated;
      try {
        const OutageOptimum opt = solve_outage_sequence(problem, {o_.gap_tolerance});
        if (opt.length < best_length()) {
          result_.found = true;
          result_.best = opt;
          result_.sequence = p.sequence;
        }
        // The complete problem is its own prefix problem: its bound bounds every extension.
        p.bound = std::max(p.bound, opt.lower_bound);
      } catch (const std::invalid_argument&) {
        // No strictly feasible point (a gap equal to a limit): skipped (docs/outage.md).
        ++result_.skipped;
      }
    } else if (o_.branch_and_bound) {
      p.bound = std::max(p.bound, prefix_bound(problem));
    }
    if (o_.branch_and_bound && cannot_beat_best(p.bound)) {
      drop(p.bound);
      return;
    }
    open_.push(std::move(p));
  }

  // A proved lower bound on every path that passes the prefix's disks in order, the goal
  // anywhere.
  [[nodiscard]] double prefix_bound(const OutageSequenceProblem& problem) const {
    const double straight = (sc_.goal - sc_.start).norm() * (1.0 - 1e-15);
    if (!o_.limits.zero()) {
      try {
        return std::max(straight, solve_outage_sequence(problem, {1e-6}).lower_bound);
      } catch (const std::invalid_argument&) {
        return straight;  // a gap equal to a limit: the straight line still bounds it
      }
    }
    SequenceProblem q;
    q.start = problem.start;
    q.goal = problem.goal;
    q.disks = problem.disks;
    std::vector<Vec2> points{q.start};
    for (std::size_t k = 1; k < q.disks.size(); ++k) {
      const geometry::Lens lens{q.disks[k - 1], q.disks[k]};
      const auto ends = lens.centre_line_ends(q.goal - q.start);
      points.push_back(0.5 * (ends.on_a + ends.on_b));
    }
    return std::max(straight, paper::prefix_lower_bound(q, points));
  }

  const Scenario& sc_;
  const OutageSearchOptions& o_;
  std::vector<std::vector<int>> graph_;
  std::vector<char> in_sequence_;
  std::priority_queue<Partial, std::vector<Partial>, ByBound> open_;
  OutageSearchResult result_;
};

}  // namespace

std::vector<std::vector<int>> outage_graph(const Scenario& scenario, const OutageLengths& limits) {
  const std::size_t n = scenario.stations.size();
  std::vector<std::vector<int>> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j && gap(scenario.disk(i), scenario.disk(j)) <= limits.reach()) g[i].push_back(static_cast<int>(j));
    }
  }
  return g;
}

OutageSearchResult search_outage_sequences(const Scenario& scenario, const OutageSearchOptions& options) {
  return Search(scenario, options).run();
}

}  // namespace cellfly::core::outage
