// cellfly link SCENARIO: the link budget behind each station's coverage radius (docs/cli.md,
// docs/model.md, docs/math.md section 1).

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/scenario_links.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

struct LinkArgs {
  std::string scenario;
  std::string json;
  InputOptionSet input;
};

nlohmann::json budget_value(bool present, double value) {
  return present ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json budget_json(const core::LinkBudget& b, std::size_t users, double radius) {
  const bool aerial = b.channel != core::Channel::FreeSpace;
  const bool power = b.power.has_value();
  return {{"model", std::string(core::to_string(b.channel))},
          {"stations", users},
          {"uav_altitude", b.uav_altitude},
          {"gbs_height", b.gbs_height},
          {"carrier_ghz", b.carrier_ghz},
          {"tx_power_dbm", budget_value(power, power ? b.power->tx_power_dbm : 0.0)},
          {"antenna_gain_dbi", budget_value(power, power ? b.power->antenna_gain_dbi : 0.0)},
          {"noise_figure_db", budget_value(power, power ? b.power->noise_figure_db : 0.0)},
          {"bandwidth_mhz", budget_value(power, power ? b.power->bandwidth_mhz : 0.0)},
          {"noise_dbm", budget_value(power, power ? b.power->noise_dbm() : 0.0)},
          {"snr_ref_db", b.snr_ref_db},
          {"snr_min_db", b.snr_min_db},
          {"margin_db", b.margin_db},
          {"threshold_db", b.snr_min_db + b.margin_db},
          {"coverage_probability", budget_value(aerial, b.coverage_probability)},
          {"radius", radius},
          {"snr_at_radius_db", b.snr_db(radius)},
          {"los_probability_at_radius", core::los_probability(b.channel, radius, b.uav_altitude)},
          {"coverage_probability_at_radius", budget_value(aerial, b.coverage_probability_at(radius))}};
}

std::string fixed_cell(double x, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << x;
  return os.str();
}

std::string link_table(const core::Scenario& sc, const std::vector<std::size_t>& users,
                       const std::vector<double>& radii, std::size_t direct) {
  std::ostringstream os;
  os << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations, "
     << core::radius_text(sc) << ")\n";
  if (!sc.links.empty()) {
    const std::vector<std::pair<std::string, int>> columns{
        {"#", 3},        {"model", 11},     {"stations", 9}, {"H m", 7},       {"Hg m", 7},
        {"fc GHz", 7},   {"P dBm", 7},      {"G dBi", 6},    {"N dBm", 8},     {"gamma0 dB", 10},
        {"s_min dB", 9}, {"margin dB", 10}, {"p", 6},        {"radius m", 10}, {"snr@r dB", 9}};
    for (const auto& [name, width] : columns) os << std::left << std::setw(width) << name;
    os << '\n';
    for (std::size_t k = 0; k < sc.links.size(); ++k) {
      const core::LinkBudget& b = sc.links[k];
      const bool aerial = b.channel != core::Channel::FreeSpace;
      const std::vector<std::string> cells{std::to_string(k),
                                           std::string(core::to_string(b.channel)),
                                           std::to_string(users[k]),
                                           fixed_cell(b.uav_altitude, 1),
                                           fixed_cell(b.gbs_height, 1),
                                           fixed_cell(b.carrier_ghz, 2),
                                           b.power ? fixed_cell(b.power->tx_power_dbm, 1) : "-",
                                           b.power ? fixed_cell(b.power->antenna_gain_dbi, 1) : "-",
                                           b.power ? fixed_cell(b.power->noise_dbm(), 1) : "-",
                                           fixed_cell(b.snr_ref_db, 2),
                                           fixed_cell(b.snr_min_db, 2),
                                           fixed_cell(b.margin_db, 2),
                                           aerial ? fixed_cell(b.coverage_probability, 3) : "-",
                                           fixed_cell(radii[k], 1),
                                           fixed_cell(b.snr_db(radii[k]), 2)};
      for (std::size_t c = 0; c < cells.size(); ++c) os << std::left << std::setw(columns[c].second) << cells[c];
      os << '\n';
    }
    os << "free-space: radius = sqrt(gamma0 / s - (H - Hg)^2) with s = s_min + margin (dB, in linear units)\n"
          "3GPP (TR 36.777 Annex B): radius = the first distance where P(snr >= s_min + margin) drops below p\n";
  }
  if (direct > 0) os << "stations with their radius given directly (no link budget): " << direct << '\n';
  return os.str();
}

void run_link(const LinkArgs& a) {
  const core::Scenario sc = read_scenario(a.scenario, a.input);
  std::vector<std::size_t> users(sc.links.size(), 0);
  std::vector<double> radii(sc.links.size(), 0.0);
  std::size_t direct = 0;
  for (const core::Station& s : sc.stations) {
    if (s.link < 0) {
      ++direct;
      continue;
    }
    ++users[static_cast<std::size_t>(s.link)];
    radii[static_cast<std::size_t>(s.link)] = s.radius;
  }
  std::ostream& human = a.json == "-" ? std::cerr : std::cout;
  human << link_table(sc, users, radii, direct);
  if (a.json.empty()) return;
  nlohmann::json budgets = nlohmann::json::array();
  for (std::size_t k = 0; k < sc.links.size(); ++k) budgets.push_back(budget_json(sc.links[k], users[k], radii[k]));
  nlohmann::json stations = nlohmann::json::array();
  for (const core::Station& s : sc.stations) {
    stations.push_back(
        {{"id", s.id}, {"radius", s.radius}, {"link", s.link < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.link)}});
  }
  write_json(a.json,
             {{"scenario", sc.name}, {"links", budgets}, {"radii", core::radii_to_json(sc)}, {"stations", stations}});
}

}  // namespace

void add_link_command(CLI::App& app) {
  auto args = std::make_shared<LinkArgs>();
  CLI::App* cmd = app.add_subcommand("link", "print the link budget behind each station's coverage radius");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--json", args->json,
                  "write the budgets and every station's radius as JSON to FILE, or - for stdout");
  args->input.add_to(*cmd);
  cmd->callback([args] { run_link(*args); });
}

}  // namespace cellfly::cli
