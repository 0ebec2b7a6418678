#include "cli_support.hpp"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cellfly/core/io/atomic_file.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_links.hpp"

namespace cellfly::cli {

std::filesystem::path scenarios_dir() {
  if (const char* env = std::getenv("CELLFLY_DATA"); env != nullptr && *env != '\0') return env;
  const std::filesystem::path local = std::filesystem::path("examples") / "scenarios";
  if (std::filesystem::is_directory(local)) return local;
  return std::filesystem::path(CELLFLY_SOURCE_DIR) / "examples" / "scenarios";
}

void write_json(const std::string& target, const nlohmann::json& doc) {
  if (target == "-") {
    std::cout << doc.dump(2) << '\n';
    return;
  }
  write_text(target, doc.dump(2) + "\n");
}

void ensure_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.empty() || std::filesystem::exists(dir, ec) || ec) return;
  if (std::filesystem::create_directories(dir, ec) && !ec) std::cerr << "cellfly: created folder " << dir.string() << '\n';
}

void write_text(const std::string& path, const std::string& text) {
  ensure_folder(std::filesystem::path(path).parent_path());
  core::write_file_atomically(path, text);
}

void PlanOptionSet::add_to(CLI::App& cmd) {
  std::string names;
  for (const core::MethodInfo& m : core::method_list()) names += (names.empty() ? "" : ", ") + m.name;
  cmd.add_option("--method", method, "planning method: " + names)->capture_default_str();
  cmd.add_option("--tolerance", options.tolerance, "relative stopping tolerance of the handover iteration")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--max-iterations", options.max_iterations, "cap on sweeps per sequence")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--no-bound", no_bound, "paper: enumerate every sequence (no branch and bound)");
  cmd.add_flag("--no-optimum-floor", no_optimum_floor,
               "paper: branch and bound on the prefix bounds alone (no union-optimum floor or seeded incumbent)");
  cmd.add_option("--max-sequences", options.max_sequences, "paper: cap on candidate sequences evaluated")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--q", options.quantisation, "method2: quantisation points per handover region")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--global-search", options.global_search,
                 "global: auto (one query over the navigation mesh, several by the network), intervals or corners")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "intervals", "corners"}));
}

core::MethodOptions PlanOptionSet::resolved() const {
  core::MethodOptions o = options;
  o.branch_and_bound = !no_bound;
  o.optimum_floor = !no_optimum_floor;
  return o;
}

void InputOptionSet::add_to(CLI::App& cmd) {
  cmd.add_flag("--strict", strict, "treat unknown keys in the input files as errors (exit 2) instead of warnings");
  cmd.add_option("--margin-db", margin_db,
                 "keep this SNR margin (dB) inside every station's threshold: the radii shrink (overrides link.margin_db; "
                 "needs link budgets)")
      ->check(CLI::Range(0.0, 1000.0));
}

core::InputWarnings InputOptionSet::warnings() const {
  return core::InputWarnings(strict ? core::InputWarnings::Policy::Strict : core::InputWarnings::Policy::Warn);
}

void print_warnings(const core::InputWarnings& warnings) {
  for (const std::string& m : warnings.messages()) std::cerr << "cellfly: warning: " << m << '\n';
}

core::Scenario read_scenario(const std::string& path, const InputOptionSet& input) {
  core::InputWarnings warnings = input.warnings();
  core::Scenario sc = core::load_scenario(path, warnings);
  print_warnings(warnings);
  if (input.margin_db) core::set_link_margin(sc, *input.margin_db, path);
  return sc;
}

std::vector<core::Query> read_queries(const std::string& path, const InputOptionSet& input) {
  core::InputWarnings warnings = input.warnings();
  std::vector<core::Query> queries = core::load_queries(path, warnings);
  print_warnings(warnings);
  return queries;
}

core::LonLatOf lonlat_of(const core::Scenario& /*scenario*/) { return {}; }  // every scenario is planar so far

void add_timeseries_options(CLI::App& cmd, std::string& file, double& dt) {
  cmd.add_option("--timeseries", file,
                 "write the flight as CSV to FILE, sampled every --dt seconds at uav.speed: t, x, y, lon, lat, "
                 "serving_station, distance_m, snr_db, margin_db");
  cmd.add_option("--dt", dt, "sampling step of --timeseries, seconds")->capture_default_str()->check(CLI::PositiveNumber);
}

std::string flight_timeseries(const core::Scenario& sc, const core::PlanResult& plan, double dt) {
  if (!plan.feasible()) return core::timeseries_csv(sc, {});
  return core::timeseries_csv(sc, core::sample_path(sc, plan, sc.uav.speed, dt), lonlat_of(sc));
}

std::string plan_summary(const core::PlanResult& r, const core::Scenario& sc) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  os << "scenario: " << (sc.name.empty() ? "-" : sc.name) << " (" << sc.stations.size() << " stations, "
     << core::radius_text(sc) << ")   method: " << r.method << '\n';
  if (!r.feasible()) {
    os << "feasible: no (" << core::to_string(r.status) << ")\n";
    return os.str();
  }
  int turning = 0;
  for (const core::Handover& h : r.handovers) turning += h.kind == core::HandoverKind::Turning ? 1 : 0;
  os << "feasible: yes   length: " << r.length << " m   time: " << r.time << " s at " << sc.uav.speed
     << " m/s (" << r.length / sc.uav.max_speed << " s at Vmax " << sc.uav.max_speed << " m/s)\n";
  os << "sequence: ";
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    os << (i ? " -> " : "") << sc.stations[static_cast<std::size_t>(r.sequence[i])].id;
  }
  os << "   (" << r.handovers.size() << " handovers: " << turning << " turning, "
     << r.handovers.size() - static_cast<std::size_t>(turning) << " non-turning)\n";
  os << "iterations: " << r.stats.iterations << (r.stats.converged ? "" : " (cap reached, not converged)")
     << "   sequences evaluated: " << r.stats.sequences_evaluated << " (pruned " << r.stats.sequences_pruned
     << ")   wall time: " << std::setprecision(3) << r.stats.wall_time_s * 1e3 << " ms\n";
  if (r.stats.fallbacks > 0) {
    os << "fallbacks: " << r.stats.fallbacks
       << " (an internal check of the method failed; the answer is the exact visibility method's)\n";
  }
  return os.str();
}

}  // namespace cellfly::cli
