#include "cellfly/core/geodetic/lonlat_scenario.hpp"

#include <sstream>

#include "cellfly/core/scenario_error.hpp"

namespace cellfly::core {

namespace {

std::string km(double metres) {
  std::ostringstream os;
  os.precision(6);
  os << metres / 1000.0 << " km";
  return os.str();
}

void check_lonlat(Vec2 p, const std::string& where) {
  if (const std::string e = lonlat_error(p); !e.empty()) throw ScenarioError(where + ": " + e);
}

void check_reach(const GeodeticProjection& projection, Vec2 p, const std::string& where) {
  const double reach = projection.reach(p);
  if (!(reach <= kMaxProjectionReach)) {
    std::ostringstream os;
    os.precision(9);
    os << where << " = [" << p.x() << ", " << p.y() << "] is " << km(reach)
       << " from the centre of the network's projection [" << projection.centre().x() << ", " << projection.centre().y()
       << "]: one projection reaches " << km(kMaxProjectionReach) << " (split the network into regions)";
    throw ScenarioError(os.str());
  }
}

// Every point of the scenario with its name in messages.
template <class Visit>
void for_each_point(Scenario& sc, Visit visit) {
  for (std::size_t i = 0; i < sc.stations.size(); ++i)
    visit(sc.stations[i].position, "stations[" + std::to_string(i) + "]");
  visit(sc.start, "start");
  visit(sc.goal, "goal");
  for (std::size_t i = 0; i < sc.queries.size(); ++i) {
    visit(sc.queries[i].start, "queries[" + std::to_string(i) + "].start");
    visit(sc.queries[i].goal, "queries[" + std::to_string(i) + "].goal");
  }
}

}  // namespace

void project_lonlat_scenario(Scenario& sc, const std::string& source) {
  std::vector<Vec2> all;
  try {
    for_each_point(sc, [&](Vec2& p, const std::string& where) {
      check_lonlat(p, where);
      all.push_back(p);
    });
    const GeodeticProjection projection = GeodeticProjection::centred_on(all);
    for_each_point(sc, [&](Vec2& p, const std::string& where) { p = checked_to_metres(projection, p, where); });
    sc.projection = projection;
  } catch (const ScenarioError& e) {
    throw ScenarioError(source + ": " + e.what());
  }
}

Vec2 checked_to_metres(const GeodeticProjection& projection, Vec2 lonlat, const std::string& where) {
  check_lonlat(lonlat, where);
  check_reach(projection, lonlat, where);
  return projection.to_metres(lonlat);
}

}  // namespace cellfly::core
