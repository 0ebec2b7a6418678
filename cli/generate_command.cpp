#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/query_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/geodetic/geodetic_projection.hpp"
#include "cellfly/core/io/opencellid_csv.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_limits.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

const core::LayoutOptions kDefaults;  // the generator's defaults are the command's

struct GenerateArgs {
  std::string layout = "uniform";
  std::size_t stations = 1000;
  double radius = kDefaults.radius;
  double isd = kDefaults.isd;
  double jitter = kDefaults.jitter;
  double holes = kDefaults.hole_probability;
  double density = 2.0;
  double width = 0.0;
  double height = 0.0;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> query_seed;
  std::size_t queries = 0;
  std::vector<double> band;
  std::string name;
  std::string out;
  std::string format = "json";
  std::vector<double> origin;
  std::uint32_t sectors = 1;
};

void require(bool ok, const std::string& message) {
  if (!ok) throw UsageError(message);
}

core::LayoutOptions layout_options(const GenerateArgs& a) {
  core::LayoutOptions o;
  o.layout = core::parse_layout(a.layout);
  o.stations = a.stations;
  require(a.stations >= 1 && a.stations <= core::kMaxStations, "--stations must be 1 to 1,000,000");
  require(std::isfinite(a.radius) && a.radius > 0.0, "--radius must be a positive number of metres");
  o.radius = a.radius;
  if (o.layout == core::Layout::Hex) {
    require(std::isfinite(a.isd) && a.isd > 0.0, "--isd must be a positive number of metres");
    require(std::isfinite(a.jitter) && a.jitter >= 0.0 && a.jitter <= 1.0,
            "--jitter must be 0 to 1 (a fraction of --isd)");
    require(std::isfinite(a.holes) && a.holes >= 0.0 && a.holes < 1.0, "--holes must be at least 0 and below 1");
    o.isd = a.isd;
    o.jitter = a.jitter;
    o.hole_probability = a.holes;
    return o;
  }
  require(std::isfinite(a.width) && a.width >= 0.0 && std::isfinite(a.height) && a.height >= 0.0,
          "--width and --height must be positive numbers of metres");
  if (a.width > 0.0 || a.height > 0.0) {
    o.width = a.width > 0.0 ? a.width : a.height;
    o.height = a.height > 0.0 ? a.height : a.width;
  } else {
    require(std::isfinite(a.density) && a.density > 0.0, "--density must be a positive number of stations per km^2");
    o.width = o.height = std::sqrt(static_cast<double>(a.stations) * 1e6 / a.density);
  }
  return o;
}

// The network as an OpenCelliD export centred at --origin (gzip when --out ends in .gz), and
// its queries as --start/--goal options in lon/lat.
void write_opencellid(const GenerateArgs& a, const core::Scenario& sc) {
  require(a.origin.size() == 2, "--format opencellid needs --origin LON,LAT (where the network's centre is)");
  const core::Vec2 origin(a.origin[0], a.origin[1]);
  if (const std::string e = core::lonlat_error(origin); !e.empty()) throw UsageError("--origin: " + e);
  require(a.sectors >= 1 && a.sectors <= 16, "--sectors must be 1 to 16");
  // The layout's centre at the origin, so the network lies around it.
  core::Scenario centred = sc;
  core::Vec2 low = sc.stations.front().position;
  core::Vec2 high = low;
  for (const core::Station& s : sc.stations) {
    low = low.cwiseMin(s.position);
    high = high.cwiseMax(s.position);
  }
  const core::Vec2 middle = 0.5 * (low + high);
  for (core::Station& s : centred.stations) s.position -= middle;
  core::OpenCellidCsvOptions o;
  o.origin = origin;
  o.sectors = a.sectors;
  std::string text = core::opencellid_csv(centred, o);
  std::ostream& log = a.out == "-" ? std::cerr : std::cout;
  if (a.out == "-") {
    std::cout << text;
  } else {
    write_text(a.out, a.out.ends_with(".gz") ? core::gzip_compress(text) : text);
  }
  log << (a.out == "-" ? "generated " : "wrote " + a.out + ": ") << sc.stations.size() * a.sectors
      << " OpenCelliD cells (" << sc.stations.size() << " sites of " << a.sectors << ")\n";
  const core::GeodeticProjection projection(origin);
  log << std::setprecision(9);
  std::vector<core::Query> missions = sc.queries;
  if (missions.empty()) missions.push_back({sc.start, sc.goal});
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const core::Vec2 s = projection.to_lonlat(missions[i].start - middle);
    const core::Vec2 g = projection.to_lonlat(missions[i].goal - middle);
    log << (sc.queries.empty() ? "mission" : "query " + std::to_string(i)) << ": --start " << s.x() << "," << s.y()
        << " --goal " << g.x() << "," << g.y() << "\n";
  }
}

void run_generate(const GenerateArgs& a) {
  const core::LayoutOptions o = layout_options(a);
  require(a.queries <= core::kMaxQueries, "--queries must be at most 1,000,000");
  core::Scenario sc = core::generate_instance(o, a.seed);
  if (!a.name.empty()) sc.name = a.name;
  if (a.queries > 0) {
    // By default the queries' seed follows the network's, so one --seed fixes the whole file.
    const std::uint64_t query_seed = a.query_seed.value_or(core::instance_seed(a.seed, 1));
    sc.queries = a.band.empty() ? core::crossing_queries(sc, a.queries, query_seed)
                                : core::mission_queries(sc, a.queries, a.band[0], a.band[1], query_seed);
  }
  if (a.format == "opencellid") return write_opencellid(a, sc);
  const std::string text = core::scenario_to_json(sc) + "\n";
  std::ostream& log = a.out == "-" ? std::cerr : std::cout;
  if (a.out == "-") {
    std::cout << text;
  } else {
    write_text(a.out, text);
  }
  log << (a.out == "-" ? "generated " : "wrote " + a.out + ": ") << sc.name << " (" << sc.stations.size()
      << " stations";
  if (a.queries > 0) {
    log << ", " << a.queries << (a.band.empty() ? " crossing" : " mission") << (a.queries == 1 ? " query" : " queries");
  }
  log << ")\n";
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "write a seeded random network (uniform or hexagonal sites) as a scenario file, with query pairs");
  cmd->add_option("--layout", args->layout, "uniform or hex (jittered hexagonal sites with holes)")
      ->capture_default_str()
      ->check(CLI::IsMember({"uniform", "hex"}));
  cmd->add_option("--stations", args->stations, "number of stations L")->capture_default_str();
  cmd->add_option("--radius", args->radius, "coverage radius R, m")->capture_default_str();
  cmd->add_option("--isd", args->isd, "hex: inter-site distance, m")->capture_default_str();
  cmd->add_option("--jitter", args->jitter, "hex: site displacement, fraction of --isd")->capture_default_str();
  cmd->add_option("--holes", args->holes, "hex: chance that a site is missing")->capture_default_str();
  cmd->add_option("--density", args->density, "uniform: stations per km^2 of a square box")->capture_default_str();
  cmd->add_option("--width", args->width, "uniform: box width, m (instead of --density)");
  cmd->add_option("--height", args->height, "uniform: box height, m (default: --width)");
  cmd->add_option("--seed", args->seed, "seed of the network and its queries")->capture_default_str();
  cmd->add_option("--query-seed", args->query_seed, "seed of the queries alone (default: derived from --seed)");
  cmd->add_option("--queries", args->queries, "also write this many start/goal pairs (\"queries\")")
      ->capture_default_str();
  cmd->add_option(
         "--query-band", args->band,
         "NEAR,FAR: queries whose goal station is NEAR..FAR m from the start (default: crossings of the network)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--name", args->name, "scenario name (default: LAYOUT-LL-seedS)");
  cmd->add_option("--out", args->out, "scenario file to write, or - for stdout")->required();
  cmd->add_option("--format", args->format,
                  "json (a scenario) or opencellid (an OpenCelliD cell export, gzip when --out ends in .gz; the "
                  "queries are printed as --start/--goal in lon/lat)")
      ->capture_default_str()
      ->check(CLI::IsMember({"json", "opencellid"}));
  cmd->add_option("--origin", args->origin, "opencellid: LON,LAT of the network's centre")->delimiter(',')->expected(2);
  cmd->add_option("--sectors", args->sectors, "opencellid: cells per site, at the site's position")
      ->capture_default_str();
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace cellfly::cli
