// Bytes decoded into a small integer-coordinate configuration (up to 8 stations with integer
// centres and radii, so tangencies, common points, nesting and duplicates hold exactly), planned
// by the exact `global` method (both searches) and the reference `visibility` method. A finding
// is a crash, a sanitizer report, a hang, an exception, a fallback, a disagreement in
// feasibility or in length (beyond 1e-9 relative), or a path that breaks the invariants of
// tests/support/plan_invariants.hpp (a leg outside its station's disk).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/visibility/visibility_planner.hpp"
#include "support/plan_invariants.hpp"

namespace {

using namespace cellfly::core;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  double coordinate() { return static_cast<double>(static_cast<std::int8_t>(next()) % 24); }  // (-24, 24)

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

Scenario decode(Bytes& in) {
  const std::uint8_t head = in.next();
  const std::size_t n = 1 + head % 8;
  // Scale 1 or a power of two, offset 0 or an integer near 1e6: all exact.
  const double scale = (head & 0x40) != 0 ? 64.0 : 1.0;
  const Vec2 offset = (head & 0x80) != 0 ? Vec2(1000003.0, -999983.0) : Vec2(0.0, 0.0);
  Scenario sc;
  for (std::size_t i = 0; i < n; ++i) {
    Station s;
    s.id = "g" + std::to_string(i);
    const double x = in.coordinate();
    const double y = in.coordinate();
    s.position = offset + scale * Vec2(x, y);
    s.radius = scale * (1 + in.next() % 13);
    sc.stations.push_back(s);
  }
  auto end_point = [&]() -> Vec2 {
    const std::uint8_t mode = in.next();
    const Station& s = sc.stations[(mode >> 2) % n];
    switch (mode % 4) {
      case 0: {  // on the circle, at an axis point
        const int k = in.next() % 4;
        const double r = s.radius;
        return s.position + Vec2(k == 0 ? r : k == 1 ? -r : 0.0, k == 2 ? r : k == 3 ? -r : 0.0);
      }
      case 1: return s.position;
      default: return offset + scale * Vec2(in.coordinate(), in.coordinate());
    }
  };
  sc.start = end_point();
  sc.goal = end_point();
  return sc;
}

[[noreturn]] void fail(const std::string& what, const Scenario& sc) {
  std::fprintf(stderr, "fuzz_global_planner: %s\n", what.c_str());
  for (const Station& s : sc.stations) {
    std::fprintf(stderr, "  station %s (%.17g, %.17g) r %.17g\n", s.id.c_str(), s.position.x(), s.position.y(),
                 s.radius);
  }
  std::fprintf(stderr, "  start (%.17g, %.17g) goal (%.17g, %.17g)\n", sc.start.x(), sc.start.y(), sc.goal.x(),
               sc.goal.y());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const Scenario sc = decode(in);
  const PlanResult reference = visibility::VisibilityPlanner().plan(sc);
  for (const auto search : {global::GlobalOptions::Search::Intervals, global::GlobalOptions::Search::Corners}) {
    global::GlobalOptions options;
    options.search = search;
    options.landmarks_from_corners = 0;
    const global::GlobalNetwork net(sc, options);
    const PlanResult r = net.query(sc.start, sc.goal);
    const std::string name = search == global::GlobalOptions::Search::Intervals ? "intervals" : "corners";
    // A network that could not be built, or a query whose internal check failed, would answer
    // with the exact visibility method (counted in fallbacks): a finding all the same.
    if (net.degenerate()) fail(name + ": the network could not be built: " + net.degenerate_reason(), sc);
    if (r.stats.fallbacks != 0) fail(name + ": fell back to visibility", sc);
    if (r.feasible() != reference.feasible()) {
      fail(name + ": " + std::string(to_string(r.status)) + " but visibility " +
               std::string(to_string(reference.status)),
           sc);
    }
    if (!r.feasible()) continue;
    if (!(std::abs(r.length - reference.length) <= 1e-9 * std::max(1.0, reference.length))) {
      fail(name + ": length " + std::to_string(r.length) + " but visibility " + std::to_string(reference.length), sc);
    }
    const std::string why = cellfly::testing::plan_violation(sc, r);
    if (!why.empty()) fail(name + ": " + why, sc);
  }
  const std::string why = cellfly::testing::plan_violation(sc, reference);
  if (!why.empty()) fail("visibility: " + why, sc);
  return 0;
}
