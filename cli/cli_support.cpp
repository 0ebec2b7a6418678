#include "cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cellfly/core/io/atomic_file.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "cellfly/core/scenario_links.hpp"

namespace cellfly::cli {

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || !(x > 0.0)) {
          return "must be a positive number, got \"" + text + "\"";
        }
        return {};
      },
      "POSITIVE");
}

std::filesystem::path scenarios_dir() {
  if (const char* env = std::getenv("CELLFLY_DATA"); env != nullptr && *env != '\0') return env;
  const std::filesystem::path local = std::filesystem::path("examples") / "scenarios";
  if (std::filesystem::is_directory(local)) return local;
  // An installed command: PREFIX/bin/cellfly and PREFIX/share/cellfly/scenarios.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "cellfly" / "scenarios";
    if (std::filesystem::is_directory(installed)) return installed;
  }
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
  if (std::filesystem::create_directories(dir, ec) && !ec)
    std::cerr << "cellfly: created folder " << dir.string() << '\n';
}

void write_text(const std::string& path, const std::string& text) {
  ensure_folder(std::filesystem::path(path).parent_path());
  core::write_file_atomically(path, text);
}

void PlanOptionSet::add_to(CLI::App& cmd) {
  std::string names;
  for (const core::MethodDescription& m : core::method_descriptions()) names += (names.empty() ? "" : ", ") + m.name;
  cmd.add_option("--method", method, "planning method: " + names + " (cellfly methods lists them)")
      ->capture_default_str();
  for (const core::MethodDescription& m : core::method_descriptions()) {
    for (const core::ParameterSpec& p : m.parameters) {
      // A parameter shared with an earlier method has its flag in that method's group.
      const bool shared =
          std::any_of(flags_.begin(), flags_.end(), [&](const Flag& f) { return f.spec->name == p.name; });
      if (shared) continue;
      Flag& f = flags_.emplace_back();
      f.spec = &p;
      const std::string group = m.name + " parameters";
      if (p.kind == core::ParameterKind::Switch) {
        f.negated = std::get<bool>(p.default_value);
        const std::string help = (f.negated ? "turn off " : "turn on ") + p.help;
        f.option = cmd.add_flag(p.cli_flag(), f.set, help)->group(group);
      } else {
        const std::string help = p.help + " (default " + core::to_string(p.default_value) + "; " + p.range_text() + ")";
        f.option = cmd.add_option(p.cli_flag(), f.text, help)->group(group);
        f.option->type_name(p.kind == core::ParameterKind::Real    ? "REAL"
                            : p.kind == core::ParameterKind::Count ? "INT"
                                                                   : "WORD");
      }
    }
  }
}

core::MethodParameters PlanOptionSet::resolved() const {
  const core::MethodDescription& chosen = core::method_description(method);
  core::MethodParameters parameters;
  for (const Flag& f : flags_) {
    if (f.option->count() == 0) continue;
    const std::string flag = f.spec->cli_flag();
    if (chosen.parameter(f.spec->name) == nullptr) {
      std::cerr << "cellfly: warning: " << flag << " is not a parameter of method " << method << "; ignored\n";
      continue;
    }
    try {
      if (f.spec->kind == core::ParameterKind::Switch) {
        parameters.set(f.spec->name, !f.negated);
      } else {
        parameters.set(f.spec->name, f.spec->parse(f.text, flag));
      }
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return parameters;
}

void InputOptionSet::add_to(CLI::App& cmd) {
  cmd.add_flag("--strict", strict, "treat unknown keys in the input files as errors (exit 2) instead of warnings");
  cmd.add_option(
         "--margin-db", margin_db,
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

core::LonLatOf lonlat_of(const core::Scenario& scenario) {
  if (!scenario.projection) return {};
  return [projection = *scenario.projection](const core::Vec2& p) {
    const core::Vec2 ll = projection.to_lonlat(p);
    return std::array<double, 2>{ll.x(), ll.y()};
  };
}

void add_timeseries_options(CLI::App& cmd, std::string& file, double& dt) {
  cmd.add_option("--timeseries", file,
                 "write the flight as CSV to FILE, sampled every --dt seconds at uav.speed: t, x, y, lon, lat, "
                 "serving_station, distance_m, snr_db, margin_db");
  cmd.add_option("--dt", dt, "sampling step of --timeseries, seconds")->capture_default_str()->check(positive_number());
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
  os << "feasible: yes   length: " << r.length << " m   time: " << r.time << " s at " << sc.uav.speed << " m/s ("
     << r.length / sc.uav.max_speed << " s at Vmax " << sc.uav.max_speed << " m/s)\n";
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
