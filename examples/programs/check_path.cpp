// Checks a hand-made path with the library: is it inside the coverage (exactly), how long is it
// (rigorously), and how far is it from the optimum? Built as build/examples/check_path.
//
//   check_path            the bundled hole map and a path through the ring's centres
//   check_path SCENARIO   the same path idea on another map: start, each station's centre in
//                         scenario order, goal

#include <iomanip>
#include <iostream>

#include "cellfly/core/scenario_json.hpp"
#include "cellfly/verify/check_trajectory.hpp"

using namespace cellfly;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(CELLFLY_EXAMPLES_DIR) + "/scenarios/hole.json";
  const core::Scenario sc = core::load_scenario(path);
  verify::Trajectory t;
  t.waypoints.push_back(sc.start);
  if (argc > 1) {
    for (const core::Station& s : sc.stations) t.waypoints.push_back(s.position);
  } else {
    // Up the left side of the ring through its stations' centres, over the top, down to the goal.
    for (int k : {4, 3, 2, 1, 0}) {
      t.waypoints.push_back(sc.stations[static_cast<std::size_t>(k)].position);
      t.sequence.push_back(k);
    }
  }
  t.waypoints.push_back(sc.goal);

  const verify::PreparedNetwork network(sc);  // build once, check many paths
  const verify::TrajectoryCheck c = verify::check_trajectory(network, sc, t);
  std::cout << std::setprecision(10) << "feasible (exact): " << (c.feasible ? "yes" : "no") << "\n"
            << "length: " << c.length << " m, proved in [" << c.length_bounds[0] << ", " << c.length_bounds[1] << "]\n"
            << "uncovered: " << c.uncovered_length << " m, at most " << c.max_violation_m << " m from the coverage\n"
            << "min margin (approximate): " << c.min_margin_m << " m\n";
  for (const verify::ServedLeg& leg : c.legs) {
    std::cout << "  leg "
              << (leg.station < 0 ? std::string("(uncovered)") : sc.stations[static_cast<std::size_t>(leg.station)].id)
              << ": " << leg.length << " m\n";
  }
  if (c.optimum) std::cout << "optimum (global): " << c.optimum->length << " m, gap " << *c.gap << "\n";
  if (c.sequence_optimum) {
    std::cout << "optimum for the path's sequence: " << c.sequence_optimum->length
              << " m (proved >= " << c.sequence_optimum->lower_bound << ")\n";
  }
  for (const std::string& w : c.warnings) std::cout << "warning: " << w << "\n";
  return 0;
}
