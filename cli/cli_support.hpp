#pragma once

#include <deque>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cellfly/core/input/input_warnings.hpp"
#include "cellfly/core/io/timeseries_csv.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario.hpp"

namespace cellfly::cli {

/// Exit codes: 0 answer given (feasible or not), 2 bad input or usage, 3 a method's limit
/// exceeded, 1 an internal error.
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitLimit = 3;

/// Bad command-line input (the scenario loader throws core::ScenarioError instead).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A CLI11 check that the value is a finite number > 0, with a short message (CLI11's own
/// PositiveNumber prints the range up to the largest double in full).
CLI::Validator positive_number();

/// The bundled scenarios folder: $CELLFLY_DATA, ./examples/scenarios, or the source tree's.
std::filesystem::path scenarios_dir();

/// Creates the folder `dir` (with its parents) when it does not exist yet, and says so in one
/// line on stderr: "cellfly: created folder DIR". Nothing when `dir` is empty or exists; when it
/// cannot be created nothing is said either, and the write into it reports the error.
void ensure_folder(const std::filesystem::path& dir);

/// Writes JSON to a file (atomically) or, for "-", to stdout as one object.
void write_json(const std::string& target, const nlohmann::json& doc);
/// Writes text to a file atomically, creating its folder (ensure_folder) when needed.
void write_text(const std::string& path, const std::string& text);

/// Thrown after a run stopped by a signal has saved its results: exit 128 + the signal (the
/// shell's convention: 130 for Ctrl-C, 143 for SIGTERM).
class InterruptedError : public std::runtime_error {
 public:
  explicit InterruptedError(int exit_code) : std::runtime_error("interrupted"), exit_code_(exit_code) {}
  [[nodiscard]] int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// The method and its parameters, for every command that plans: --method and one flag per
/// parameter of core::method_descriptions(), grouped by method in the help.
class PlanOptionSet {
 public:
  std::string method = "paper";
  void add_to(CLI::App& cmd);
  /// The parameters given, checked (UsageError naming the flag otherwise). A parameter that
  /// `method` does not have is ignored with a warning on stderr.
  [[nodiscard]] core::MethodParameters resolved() const;

 private:
  struct Flag {
    const core::ParameterSpec* spec = nullptr;
    CLI::Option* option = nullptr;
    std::string text;      // the value given
    bool negated = false;  // a switch that is on by default, given as --no-...
    bool set = false;
  };
  std::deque<Flag> flags_;  // CLI11 keeps pointers to text and set
};

/// How the commands that read scenarios read them: `--strict` (unknown keys in input files are
/// errors, exit 2) and `--margin-db` (every link budget keeps that SNR margin).
struct InputOptionSet {
  bool strict = false;
  std::optional<double> margin_db;
  void add_to(CLI::App& cmd);
  [[nodiscard]] core::InputWarnings warnings() const;
};

/// Prints each message as one line `cellfly: warning: MESSAGE` on stderr.
void print_warnings(const core::InputWarnings& warnings);

/// core::load_scenario with its warnings printed (under --strict an unknown key throws), and
/// the margin of --margin-db applied (core::set_link_margin).
core::Scenario read_scenario(const std::string& path, const InputOptionSet& input = {});
/// core::load_queries with its warnings printed.
std::vector<core::Query> read_queries(const std::string& path, const InputOptionSet& input = {});

/// Longitude/latitude of the scenario's planar points for the outputs that carry them
/// (--timeseries): empty for planar scenarios, the inverse of the loader's projection for a
/// scenario in lon/lat.
core::LonLatOf lonlat_of(const core::Scenario& scenario);

/// `--timeseries FILE` and `--dt SECONDS` on a command that plans one flight.
void add_timeseries_options(CLI::App& cmd, std::string& file, double& dt);
/// The plan's flight as the CSV of core::timeseries_csv, sampled every dt seconds at uav.speed;
/// the header alone for an infeasible plan.
std::string flight_timeseries(const core::Scenario& scenario, const core::PlanResult& plan, double dt);

/// A human summary of one plan, a few lines.
std::string plan_summary(const core::PlanResult& result, const core::Scenario& scenario);

}  // namespace cellfly::cli
