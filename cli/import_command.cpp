// cellfly import opencellid FILE --out SCENARIO.json: an OpenCelliD cell export as a lon/lat
// scenario (docs/import.md).

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cellfly/core/geodetic/geodetic_projection.hpp"
#include "cellfly/core/input/opencellid.hpp"
#include "cellfly/core/input/opencellid_scenario.hpp"
#include "cellfly/core/scenario_links.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "opencellid_options.hpp"

namespace cellfly::cli {

namespace {

struct ImportArgs {
  std::string file;
  std::string out;
  std::string name;
  std::string start;
  std::string goal;
  bool strict = false;
  OpenCellidOptionSet network;
};

// A LON,LAT option, checked as a point of a lon/lat scenario.
std::optional<core::Vec2> lonlat_option(const std::string& value, const std::string& option) {
  if (value.empty()) return std::nullopt;
  const std::size_t comma = value.find(',');
  double lon = 0.0;
  double lat = 0.0;
  char tail = 0;
  std::istringstream in(comma == std::string::npos ? value : value.substr(0, comma) + " " + value.substr(comma + 1));
  if (comma == std::string::npos || !(in >> lon >> lat) || (in >> tail)) {
    throw UsageError(option + " " + value + ": expected two numbers LON,LAT");
  }
  const core::Vec2 p(lon, lat);
  if (const std::string e = core::lonlat_error(p); !e.empty()) throw UsageError(option + " " + value + ": " + e);
  return p;
}

void run_import(const ImportArgs& a) {
  const core::ImportCoverage coverage = a.network.coverage();
  const core::ImportMission mission{lonlat_option(a.start, "--start"), lonlat_option(a.goal, "--goal")};
  const core::CellNetwork network = core::read_opencellid(a.file, a.network.reader(a.strict));
  const std::string name = a.name.empty() ? std::filesystem::path(a.file).stem().string() : a.name;
  // The scenario as plan will load it: the link, the projection's reach and the mission checked
  // before anything is printed (a failing run prints one line).
  const core::Scenario sc = core::cell_network_scenario(network, coverage, mission, name, a.file);
  std::ostream& log = a.out == "-" ? std::cerr : std::cout;
  log << core::report_text(network.report);
  const std::string description = "OpenCelliD cells of " + std::filesystem::path(a.file).filename().string() + ": " +
                                  std::to_string(network.report.kept) + " cells, " +
                                  std::to_string(sc.stations.size()) + " stations";
  const std::string text = core::cell_network_json(network, coverage, mission, name, description);
  if (a.out == "-") {
    std::cout << text;
  } else {
    write_text(a.out, text);
  }
  log << "wrote " << (a.out == "-" ? "the scenario" : a.out) << ": " << sc.stations.size() << " stations, "
      << core::radius_text(sc) << ", projection centre [" << sc.projection->centre().x() << ", "
      << sc.projection->centre().y() << "]\n";
  if (!mission.start || !mission.goal) {
    log << "start and goal: the first station's position; give plan --start LON,LAT --goal LON,LAT\n";
  }
}

}  // namespace

void add_import_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("import", "turn a network from another format into a scenario file");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ImportArgs>();
  CLI::App* ocid = cmd->add_subcommand(
      "opencellid",
      "an OpenCelliD cell export (CSV, with or without its header line, plain or gzip) as a lon/lat scenario: "
      "filtered, co-located cells merged into one station. The range column is the extent of the measurements a "
      "cell was seen in, not a coverage radius: it is not used unless --range-as-radius");
  ocid->add_option("file", args->file, "the export: cell_towers.csv[.gz] or a per-country MCC.csv.gz")->required();
  ocid->add_option("--out", args->out, "scenario file to write, or - for stdout")->required();
  ocid->add_option("--name", args->name, "scenario name (default: the file's name)");
  ocid->add_option("--start", args->start, "take-off point LON,LAT (default: the first station's position)");
  ocid->add_option("--goal", args->goal, "landing point LON,LAT (default: the first station's position)");
  ocid->add_flag("--strict", args->strict, "a malformed row is an error (exit 2) instead of a counted, skipped row");
  args->network.add_to(*ocid, "Network");
  ocid->callback([args] { run_import(*args); });
}

}  // namespace cellfly::cli
