#include "cellfly/core/paper/sequence_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <string>

#include "cellfly/core/paper/prefix_bound.hpp"
#include "cellfly/core/path_cover.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/sequence_exact/bend_point_graph.hpp"
#include "cellfly/core/sequence_exact/dual_bound.hpp"
#include "cellfly/core/sequence_problem.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "cellfly/geometry/lens.hpp"

namespace cellfly::core::paper {

namespace {

// Iteration settings for bounding a partial sequence: any path gives a valid bound, so a
// looser, shorter run is enough.
constexpr AlternatingOptions kPrefixIteration{1e-9, 200};
constexpr double kPruneMargin = 1e-9;

struct Partial {
  std::vector<int> sequence;
  std::vector<Vec2> handovers;  // u_1..u_{k-1} of the relaxed prefix, for warm starts
  double bound = 0.0;
  double proved = 0.0;  // the prefix bound alone (directed rounding), without the floor
  long rank = 0;        // the bound quantised to kPruneMargin of the start-goal scale, for ordering
};

// Smallest bound first; among bounds equal to the pruning margin, the shorter sequence first:
// it is the likelier to reach the goal without redundant stations, on which the iteration
// tends to stall, and so to give a tight incumbent early.
struct ByBound {
  bool operator()(const std::shared_ptr<Partial>& a, const std::shared_ptr<Partial>& b) const {
    if (a->rank != b->rank) return a->rank > b->rank;
    if (a->sequence.size() != b->sequence.size()) return a->sequence.size() > b->sequence.size();
    return a->bound > b->bound;
  }
};

class Search {
 public:
  Search(const Scenario& sc, const AssociationGraph& g, const SequenceSearchOptions& o)
      : sc_(sc),
        graph_(g),
        options_(o),
        in_sequence_(sc.stations.size(), 0),
        rank_quantum_(kPruneMargin * std::max(1.0, (sc.goal - sc.start).norm())) {}

  SequenceSearchResult run() {
    if (options_.branch_and_bound) {
      for (const std::vector<int>& sequence : options_.first_sequences) {
        if (is_candidate(sequence)) evaluate(sequence);
      }
      if (options_.optimum_floor) seed_with_union_optimum();
      best_first();
    } else {
      for (int s : graph_.start_stations()) depth_first(s);
    }
    return std::move(result_);
  }

 private:
  [[nodiscard]] double best_length() const {
    return result_.found ? result_.best.length : std::numeric_limits<double>::infinity();
  }

  // A partial sequence is dropped when no completion can beat the best by more than
  // kPruneMargin relative: the answer is then within that margin of the exhaustive one.
  [[nodiscard]] bool cannot_beat_best(double bound) const { return bound >= best_length() * (1.0 - kPruneMargin); }

  void evaluate(const std::vector<int>& sequence) {
    if (result_.evaluated.size() >= options_.max_sequences) {
      throw LimitError("paper: more than " + std::to_string(options_.max_sequences) +
                       " candidate sequences; raise --max-sequences or use --method global");
    }
    // Complete sequences start cold, from the paper's centre-line points, so that the reported
    // iteration counts are the paper's own (warm starts serve only the bounds).
    AlternatingResult r = alternate_handovers(make_sequence_problem(sc_, sequence), options_.iteration);
    result_.total_iterations += r.iterations;
    result_.evaluated.push_back({sequence, r.length, r.iterations, r.converged});
    if (!result_.found || r.length < result_.best.length) {
      result_.found = true;
      result_.best_sequence = sequence;
      result_.best = std::move(r);
    }
  }

  // The union's shortest path is no longer than any sequence's path (the visibility method
  // works on the disks enlarged by the membership slack, so it errs low, never high; the
  // factor covers the rounding of its sum). Its own association sequences, evaluated by the
  // paper's iteration, are the first incumbents: when the iteration reaches the optimum on it,
  // every partial sequence is pruned at once.
  void seed_with_union_optimum() {
    PlanResult optimum;
    try {
      optimum = visibility::VisibilityPlanner().plan(sc_);
    } catch (const LimitError&) {
      return;
    }
    if (!optimum.feasible()) return;
    result_.floor = optimum.length * (1.0 - 1e-12);
    // Two sequences of that path: the nearest-station one, and the fewest stations covering it
    // (the iteration stalls less often without redundant stations).
    const std::vector<int> fewest = fewest_stations_along(sc_, optimum.waypoints);
    if (is_candidate(fewest)) evaluate(fewest);
    if (optimum.sequence != fewest && is_candidate(optimum.sequence)) evaluate(optimum.sequence);
  }

  [[nodiscard]] bool is_candidate(const std::vector<int>& sequence) const {
    if (sequence.empty()) return false;
    const auto& starts = graph_.start_stations();
    if (std::find(starts.begin(), starts.end(), sequence.front()) == starts.end()) return false;
    if (!graph_.covers_goal(sequence.back())) return false;
    std::vector<char> used(sc_.stations.size(), 0);
    for (std::size_t n = 0; n < sequence.size(); ++n) {
      const int b = sequence[n];
      if (b < 0 || static_cast<std::size_t>(b) >= used.size() || used[static_cast<std::size_t>(b)]) return false;
      used[static_cast<std::size_t>(b)] = 1;
      if (n == 0) continue;
      const auto& next = graph_.neighbours(sequence[n - 1]);
      if (std::find(next.begin(), next.end(), b) == next.end()) return false;
    }
    return true;
  }

  void count_expansion() {
    if (++result_.expansions > static_cast<long>(options_.max_expansions)) {
      throw LimitError("paper: more than " + std::to_string(options_.max_expansions) +
                       " partial sequences; the network is too large for sequence enumeration"
                       " (use --method global)");
    }
  }

  std::shared_ptr<Partial> make_partial(std::vector<int> sequence, const std::vector<Vec2>* warm) {
    auto node = std::make_shared<Partial>();
    node->sequence = std::move(sequence);
    SequenceProblem prefix = make_sequence_problem(sc_, node->sequence);
    // Bound the relaxed prefix whose last leg runs straight to the goal: optimise the
    // handovers towards the goal's nearest point in the last disk, then take the dual bound.
    SequenceProblem towards = prefix;
    towards.goal = geometry::clamp_into(prefix.disks.back(), sc_.goal);
    AlternatingResult r = alternate_handovers(towards, kPrefixIteration, warm);
    r.points.pop_back();
    node->proved = prefix_lower_bound(prefix, r.points);
    node->bound = std::max(node->proved, result_.floor);
    node->handovers.assign(r.points.begin() + 1, r.points.end());
    if (!cannot_beat_best(node->bound)) {
      const double exact = exact_prefix_bound(prefix);
      node->proved = std::max(node->proved, exact);
      node->bound = std::max(node->bound, exact);
    }
    node->rank = static_cast<long>(std::floor(node->bound / rank_quantum_));
    return node;
  }

  // A tighter proved bound on the relaxed prefix (the last leg is freed by appending a virtual
  // disk that contains the last disk and the goal): the dual bound at the shortest path over
  // the bend points, with the zero-length runs' directions chosen to maximise it. Used only
  // where the cheap bound cannot prune: near-ties with the incumbent, where the iteration's
  // own directions are poor.
  double exact_prefix_bound(const SequenceProblem& prefix) const {
    SequenceProblem relaxed = prefix;
    const Disk& last = prefix.disks.back();
    if (!last.contains(prefix.goal)) {
      relaxed.disks.push_back({prefix.goal, (prefix.goal - last.center).norm() + 2.0 * last.radius});
    }
    const sequence_exact::BendPointPath path = sequence_exact::shortest_bend_point_path(relaxed);
    if (!path.found) return 0.0;
    return sequence_exact::dual_lower_bound(relaxed, sequence_exact::leg_directions(relaxed, path.points));
  }

  void best_first() {
    std::priority_queue<std::shared_ptr<Partial>, std::vector<std::shared_ptr<Partial>>, ByBound> open;
    for (int s : graph_.start_stations()) {
      count_expansion();
      open.push(make_partial({s}, nullptr));
    }
    while (!open.empty()) {
      std::shared_ptr<Partial> node = open.top();
      open.pop();
      if (cannot_beat_best(node->bound)) {
        result_.pruned += static_cast<long>(open.size()) + 1;
        note_pruned(*node);
        for (; !open.empty(); open.pop()) note_pruned(*open.top());
        break;
      }
      const int last = node->sequence.back();
      if (graph_.covers_goal(last)) evaluate(node->sequence);
      std::vector<char> used(sc_.stations.size(), 0);
      for (int b : node->sequence) used[static_cast<std::size_t>(b)] = 1;
      for (int next : graph_.neighbours(last)) {
        if (used[static_cast<std::size_t>(next)]) continue;
        count_expansion();
        std::vector<int> seq = node->sequence;
        seq.push_back(next);
        std::vector<Vec2> warm = node->handovers;
        warm.push_back(
            geometry::Lens{sc_.disk(static_cast<std::size_t>(last)), sc_.disk(static_cast<std::size_t>(next))}
                .centre_line_ends(sc_.goal - sc_.start)
                .on_a);
        auto child = make_partial(std::move(seq), &warm);
        if (cannot_beat_best(child->bound)) {
          ++result_.pruned;
          note_pruned(*child);
          continue;
        }
        open.push(std::move(child));
      }
    }
  }

  void note_pruned(const Partial& node) { result_.pruned_bound = std::min(result_.pruned_bound, node.proved); }

  // Exhaustive enumeration of every simple U0 -> UF path (the reference for the bound).
  void depth_first(int station) {
    count_expansion();
    path_.push_back(station);
    in_sequence_[static_cast<std::size_t>(station)] = 1;
    if (graph_.covers_goal(station)) evaluate(path_);
    for (int next : graph_.neighbours(station)) {
      if (!in_sequence_[static_cast<std::size_t>(next)]) depth_first(next);
    }
    in_sequence_[static_cast<std::size_t>(station)] = 0;
    path_.pop_back();
  }

  const Scenario& sc_;
  const AssociationGraph& graph_;
  const SequenceSearchOptions& options_;
  std::vector<char> in_sequence_;
  std::vector<int> path_;
  double rank_quantum_;
  SequenceSearchResult result_;
};

}  // namespace

SequenceSearchResult search_sequences(const Scenario& scenario, const AssociationGraph& graph,
                                      const SequenceSearchOptions& options) {
  return Search(scenario, graph, options).run();
}

}  // namespace cellfly::core::paper
