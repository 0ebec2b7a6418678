#include "cellfly/core/io/timeseries_csv.hpp"

#include <iomanip>
#include <sstream>

namespace cellfly::core {

namespace {

// A station id as one CSV field (RFC 4180 quoting when it holds a comma, quote or line break).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string timeseries_csv(const Scenario& sc, const std::vector<PathSample>& samples, const LonLatOf& lonlat) {
  std::ostringstream os;
  os << std::setprecision(12);
  os << "t,x,y,lon,lat,serving_station,distance_m,snr_db,margin_db\n";
  for (const PathSample& p : samples) {
    const auto i = static_cast<std::size_t>(p.station);
    os << p.t << ',' << p.point.x() << ',' << p.point.y() << ',';
    if (lonlat) {
      const std::array<double, 2> ll = lonlat(p.point);
      os << ll[0] << ',' << ll[1] << ',';
    } else {
      os << ",,";
    }
    os << csv_field(sc.stations[i].id) << ',' << p.distance << ',';
    if (const LinkBudget* link = sc.link_of(i)) {
      const double snr = link->snr_db(p.distance);
      os << snr << ',' << snr - link->snr_min_db;
    } else {
      os << ',';
    }
    os << '\n';
  }
  return os.str();
}

}  // namespace cellfly::core
