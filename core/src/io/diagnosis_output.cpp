#include "cellfly/core/io/diagnosis_output.hpp"

#include <iomanip>
#include <sstream>

namespace cellfly::core {

namespace {

using nlohmann::json;

void put_point(json& out, const std::string& key, const Vec2& p, const Scenario& sc) {
  out[key] = json::array({p.x(), p.y()});
  if (sc.projection) {
    const Vec2 q = sc.projection->to_lonlat(p);
    out[key + "_lonlat"] = json::array({q.x(), q.y()});
  }
}

const std::string& id(const Scenario& sc, int k) { return sc.stations[static_cast<std::size_t>(k)].id; }

json nearest_json(const NearestCoverage& n, const Scenario& sc) {
  json out = {{"station", id(sc, n.station)}, {"distance", n.distance}};
  put_point(out, "point", n.point, sc);
  return out;
}

json gap_json(const CoverageGap& g, const Scenario& sc) {
  json out = {{"distance", g.distance}, {"from", id(sc, g.from)}, {"to", id(sc, g.to)}};
  put_point(out, "from_point", g.from_point, sc);
  put_point(out, "to_point", g.to_point, sc);
  return out;
}

std::string point_text(const Vec2& p, const Scenario& sc) {
  std::ostringstream os;
  os << std::setprecision(9);
  if (sc.projection) {
    const Vec2 q = sc.projection->to_lonlat(p);
    os << std::setprecision(8) << "(lon " << q.x() << ", lat " << q.y() << ")";
  } else {
    os << "(" << p.x() << ", " << p.y() << ")";
  }
  return os.str();
}

}  // namespace

nlohmann::json diagnosis_to_json(const InfeasibilityDiagnosis& d, const Scenario& sc) {
  json out;
  out["start"] = d.start ? nearest_json(*d.start, sc) : json(nullptr);
  out["goal"] = d.goal ? nearest_json(*d.goal, sc) : json(nullptr);
  out["bottleneck"] = d.bottleneck ? gap_json(*d.bottleneck, sc) : json(nullptr);
  json outages = json::array();
  for (const CoverageGap& g : d.outages) outages.push_back(gap_json(g, sc));
  out["outages"] = outages;
  if (!d.note.empty()) out["note"] = d.note;
  return out;
}

std::string diagnosis_text(const InfeasibilityDiagnosis& d, const Scenario& sc) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  auto nearest = [&](const char* what, const NearestCoverage& n) {
    os << what << " uncovered: " << n.distance << " m from the coverage of " << id(sc, n.station)
       << " (nearest covered point " << point_text(n.point, sc) << ")\n";
  };
  if (d.start) nearest("start", *d.start);
  if (d.goal) nearest("goal", *d.goal);
  if (d.bottleneck) {
    const CoverageGap& g = *d.bottleneck;
    os << "least outage to connect start and goal: " << g.distance << " m, between " << id(sc, g.from) << " at "
       << point_text(g.from_point, sc) << " and " << id(sc, g.to) << " at " << point_text(g.to_point, sc) << " ("
       << d.outages.size() << (d.outages.size() == 1 ? " gap" : " gaps") << " on the way)\n";
  }
  if (!d.note.empty()) os << "diagnosis: " << d.note << "\n";
  return os.str();
}

}  // namespace cellfly::core
