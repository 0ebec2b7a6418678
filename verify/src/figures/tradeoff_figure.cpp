#include "cellfly/verify/figures/tradeoff_figure.hpp"

#include <iomanip>
#include <sstream>

#include "cellfly/verify/figures/line_chart.hpp"

namespace cellfly::verify {

namespace {

std::string speed_text(const std::string& name, double v) {
  std::ostringstream os;
  os << name << " = " << std::fixed << std::setprecision(1) << v << " m/s";
  return os.str();
}

}  // namespace

std::string tradeoff_svg(const core::EnergyParams& params, const core::TimeEnergyTradeoff& t,
                         const std::string& title) {
  ChartOptions options;
  options.title = title.empty() ? "Time-energy trade-off" : title;
  options.x_label = "mission time T (s)";
  options.y_label = "propulsion energy E (kJ)";
  LineChart chart(options);

  Series boundary;
  boundary.label = "Pareto boundary, V in [V_mr, Vmax]";
  boundary.colour = "#d62728";
  for (const core::TimeEnergyPoint& p : t.boundary) {
    boundary.x.push_back(p.time);
    boundary.y.push_back(p.energy / 1000.0);
  }

  Series slow;
  slow.label = "dominated: V < V_mr";
  slow.colour = "#999999";
  slow.dashed = true;
  const double v_slow = 0.5 * t.min_energy_speed;
  constexpr int kSlowSamples = 60;
  for (int k = 0; k <= kSlowSamples; ++k) {
    const double v = t.min_energy_speed + (v_slow - t.min_energy_speed) * k / kSlowSamples;
    const core::TimeEnergyPoint p = core::time_energy_at(params, t.distance, v);
    slow.x.push_back(p.time);
    slow.y.push_back(p.energy / 1000.0);
  }
  chart.add(boundary);
  chart.add(slow);

  chart.mark(
      {t.min_time.time, t.min_time.energy / 1000.0, "(Tmin, E_Tmin): " + speed_text("Vmax", t.max_speed), "#d62728"});
  chart.mark({t.min_energy.time, t.min_energy.energy / 1000.0,
              "(T_Emin, Emin): " + speed_text("V_mr", t.min_energy_speed), "#1f77b4", true});
  if (t.min_power_speed < t.min_energy_speed && t.min_power_speed >= v_slow) {
    const core::TimeEnergyPoint p = core::time_energy_at(params, t.distance, t.min_power_speed);
    chart.mark({p.time, p.energy / 1000.0, "least power: " + speed_text("V_mp", t.min_power_speed), "#555555"});
  }
  return chart.svg();
}

}  // namespace cellfly::verify
