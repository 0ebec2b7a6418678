#include "cellfly/core/io/tradeoff_csv.hpp"

#include <charconv>
#include <sstream>

namespace cellfly::core {

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

}  // namespace

std::string tradeoff_csv(const TimeEnergyTradeoff& t, const std::string& context) {
  std::ostringstream os;
  os << "# cellfly time-energy trade-off" << (context.empty() ? "" : ": " + context) << '\n';
  os << "# path length D = " << shortest(t.distance) << " m, Vmax = " << shortest(t.max_speed)
     << " m/s, minimum-power speed = " << shortest(t.min_power_speed)
     << " m/s, minimum-energy speed = " << shortest(t.min_energy_speed) << " m/s\n";
  os << "# units: speed m/s, time s, energy J; rows from (Tmin, E_Tmin) to (T_Emin, Emin)\n";
  os << "speed,time,energy\n";
  for (const TimeEnergyPoint& p : t.boundary) {
    os << shortest(p.speed) << ',' << shortest(p.time) << ',' << shortest(p.energy) << '\n';
  }
  return os.str();
}

}  // namespace cellfly::core
