// Bytes decoded into a small scenario (up to 7 stations on a quarter-unit grid, so that
// tangent, coincident, nested and collinear disks and boundary starts come up often), planned
// by core::paper::PaperPlanner with small caps. A finding is a crash, a sanitizer report, a
// hang, an exception other than LimitError, a feasible answer that breaks the invariants of
// tests/support/plan_invariants.hpp, an infeasible status that contradicts the coverage, or
// branch and bound disagreeing with exhaustive enumeration.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "cellfly/core/association_graph.hpp"
#include "cellfly/core/paper/paper_planner.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "support/plan_invariants.hpp"

namespace {

using namespace cellfly::core;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  double grid() { return static_cast<double>(static_cast<std::int8_t>(next())) * 0.25; }  // [-32, 32)

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

struct Frame {
  double scale;
  double x0;
  double y0;
};
// Unit scale, the paper's 500 m cells (grid step 125 m), 5 m steps around (1e6, -1e6), and unit
// steps at 3.9e6 m, near the loader's precision limit for radii of 0.25 (docs/numerics.md).
constexpr Frame kFrames[] = {{1.0, 0.0, 0.0}, {125.0, 0.0, 0.0}, {5.0, 1e6, -1e6}, {1.0, 3.9e6, -3.9e6}};

Scenario decode(Bytes& in) {
  const std::uint8_t head = in.next();
  const Frame& frame = kFrames[head & 3];
  const double scale = frame.scale;
  const Vec2 offset(frame.x0, frame.y0);
  const std::size_t n = 1 + (head >> 2) % 7;
  Scenario sc;
  for (std::size_t i = 0; i < n; ++i) {
    Station s;
    s.id = "g" + std::to_string(i);
    const double x = in.grid() * 0.25;  // centres on [-8, 8) in quarter units
    const double y = in.grid() * 0.25;
    s.position = offset + scale * Vec2(x, y);
    s.radius = scale * (0.25 + 0.25 * (in.next() % 16));  // 0.25 .. 4
    sc.stations.push_back(s);
  }
  auto end_point = [&]() -> Vec2 {
    const std::uint8_t mode = in.next();
    if (mode % 4 == 0) {  // on a station's circle
      const Station& s = sc.stations[(mode >> 2) % n];
      const double t = in.next() * (2.0 * std::numbers::pi / 256.0);
      return s.position + s.radius * Vec2(std::cos(t), std::sin(t));
    }
    if (mode % 4 == 1) return sc.stations[(mode >> 2) % n].position;  // on a centre
    const double x = in.grid() * 0.25;
    const double y = in.grid() * 0.25;
    return offset + scale * Vec2(x, y);
  };
  sc.start = end_point();
  const std::uint8_t same = in.next();
  sc.goal = same % 8 == 0 ? sc.start : end_point();
  return sc;
}

[[noreturn]] void fail(const std::string& what, const Scenario& sc) {
  std::fprintf(stderr, "fuzz_paper_planner: %s\n", what.c_str());
  for (const Station& s : sc.stations) {
    std::fprintf(stderr, "  station %s (%.17g, %.17g) r %.17g\n", s.id.c_str(), s.position.x(), s.position.y(),
                 s.radius);
  }
  std::fprintf(stderr, "  start (%.17g, %.17g) goal (%.17g, %.17g)\n", sc.start.x(), sc.start.y(), sc.goal.x(),
               sc.goal.y());
  std::abort();
}

PlanResult plan(const Scenario& sc, bool bound) {
  paper::SequenceSearchOptions o;
  o.branch_and_bound = bound;
  o.max_sequences = 5000;
  o.max_expansions = 50000;
  o.iteration.max_iterations = 3000;
  return paper::PaperPlanner(o).plan(sc);
}

// Coverage of the ends, decided here away from the tolerance's edge only: the planner works in
// coordinates relative to the start, whose rounding may differ from these at the edge.
void check_status(const Scenario& sc, const PlanResult& r) {
  bool start_inside = false;
  bool goal_inside = false;
  bool start_near = false;
  bool goal_near = false;
  for (const Station& s : sc.stations) {
    const double slack = cellfly::geometry::slack(s.radius);
    start_inside = start_inside || s.disk().signed_distance(sc.start) <= 0.5 * slack;
    goal_inside = goal_inside || s.disk().signed_distance(sc.goal) <= 0.5 * slack;
    start_near = start_near || s.disk().signed_distance(sc.start) <= 2.0 * slack;
    goal_near = goal_near || s.disk().signed_distance(sc.goal) <= 2.0 * slack;
  }
  if (r.status == PlanStatus::StartUncovered && start_inside) fail("start covered but reported uncovered", sc);
  if (r.status == PlanStatus::GoalUncovered && goal_inside) fail("goal covered but reported uncovered", sc);
  if (r.feasible() && !(start_near && goal_near)) fail("feasible with an uncovered end", sc);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const Scenario sc = decode(in);
  PlanResult bounded;
  PlanResult exhaustive;
  try {
    bounded = plan(sc, true);
    exhaustive = plan(sc, false);
  } catch (const LimitError&) {
    return 0;
  }
  for (const PlanResult* r : {&bounded, &exhaustive}) {
    check_status(sc, *r);
    const std::string why = cellfly::testing::plan_violation(sc, *r);
    if (!why.empty()) fail(why, sc);
  }
  if (bounded.status != exhaustive.status) fail("branch and bound and enumeration disagree on the status", sc);
  if (bounded.feasible()) {
    // Pruning drops only sequences whose proved lower bound is not below the best found.
    const double tol = 1e-9 * std::max(1.0, exhaustive.length) + 1e-9;
    if (std::abs(bounded.length - exhaustive.length) > tol) {
      fail("branch and bound " + std::to_string(bounded.length) + " differs from enumeration " +
               std::to_string(exhaustive.length),
           sc);
    }
  }
  return 0;
}
