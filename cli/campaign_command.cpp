#include <atomic>
#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "cellfly/verify/campaign/campaign_runner.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "outage_flags.hpp"

namespace cellfly::cli {

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void on_interrupt(int signal) {
  g_signal.store(signal);
  g_interrupted.store(true);
}

/// Ctrl-C (SIGINT) or SIGTERM (kill, scancel, a batch system's time limit) once: finish the
/// pairs running, keep every row, exit 128 + signal. Twice: the default action (the rows
/// already written are kept; an unfinished last line is dropped on --resume).
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted.store(false);
    g_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &previous_int_);
    sigaction(SIGTERM, &sa, &previous_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

struct CampaignArgs {
  std::string config_file;
  std::size_t instances = 0;
  std::vector<std::size_t> stations;
  std::string layout;
  double radius = 0.0;
  std::uint64_t seed = 0;
  std::vector<std::string> methods;
  unsigned threads = 1;
  std::string shard;
  bool resume = false;
  bool no_progress = false;
  std::string out;
  OutageFlags outage;  ///< --max-outage, --total-outage: the limits of every instance
  // Which options were given (CLI11 fills these after parsing).
  CLI::Option* o_instances = nullptr;
  CLI::Option* o_stations = nullptr;
  CLI::Option* o_layout = nullptr;
  CLI::Option* o_radius = nullptr;
  CLI::Option* o_seed = nullptr;
  CLI::Option* o_methods = nullptr;
  CLI::Option* o_shard = nullptr;
};

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
};

verify::CampaignConfig read_config_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError(path + ": cannot be read");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error&) {
    throw UsageError(path + ": not valid JSON");
  }
  return verify::campaign_config_from_json(doc, path);
}

std::string scientific(double v) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(2) << v;
  return os.str();
}

/// One line per method: rows, feasible, gap and time distributions, from summary.json.
void print_summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  if (!in) return;
  const nlohmann::ordered_json s = nlohmann::ordered_json::parse(in);
  std::cout << std::left << std::setw(12) << "method" << std::right << std::setw(7) << "rows" << std::setw(9)
            << "feasible" << std::setw(8) << "failed" << std::setw(12) << "gap median" << std::setw(11) << "gap p95"
            << std::setw(11) << "gap max" << std::setw(13) << "time median" << std::setw(11) << "time p95" << '\n';
  for (const auto& [name, m] : s["methods"].items()) {
    auto cell = [&](const char* key, const char* stat, bool seconds) {
      const nlohmann::ordered_json& d = m[key];
      if (d.is_null()) return std::string("-");
      if (!seconds) return scientific(d[stat].get<double>());
      std::ostringstream os;
      os << std::setprecision(3) << d[stat].get<double>() * 1e3 << " ms";
      return os.str();
    };
    std::cout << std::left << std::setw(12) << name << std::right << std::setw(7) << m["rows"].get<long>()
              << std::setw(9) << m["feasible"].get<long>() << std::setw(8) << m["failed"].get<long>() << std::setw(12)
              << cell("gap", "median", false) << std::setw(11) << cell("gap", "p95", false) << std::setw(11)
              << cell("gap", "max", false) << std::setw(13) << cell("time_s", "median", true) << std::setw(11)
              << cell("time_s", "p95", true) << '\n';
  }
}

void run_campaign_command(const CampaignArgs& a) {
  if (a.out.empty()) throw UsageError("campaign: --out DIR is required");
  const fs::path out(a.out);
  const bool stored = a.resume && fs::exists(out / "campaign.json");

  // Base: the stored campaign when resuming, else --config, else the defaults; the options
  // given on the command line then override (a resumed campaign must not change).
  verify::CampaignConfig config;
  verify::Shard shard;
  if (stored) {
    const verify::StoredCampaign s = verify::read_stored_campaign(out);
    config = s.config;
    shard = s.shard;
  }
  if (!a.config_file.empty()) config = read_config_file(a.config_file);
  if (a.o_instances->count()) config.instances = a.instances;
  if (a.o_stations->count()) config.stations = a.stations;
  if (a.o_layout->count()) config.layout.layout = core::parse_layout(a.layout);
  if (a.o_radius->count()) config.layout.radius = a.radius;
  if (a.o_seed->count()) config.seed = a.seed;
  if (a.o_methods->count()) config.methods = a.methods;
  if (a.o_shard->count()) shard = verify::parse_shard(a.shard);
  core::Scenario limits;
  limits.outage = config.outage;
  if (a.outage.apply_limits(limits)) config.outage = limits.outage;
  verify::validate(config);
  const core::MethodParameters method_options = config.method_options;
  const verify::MethodRunners runners = verify::MethodRunners::standard(method_options);
  runners.require(config.methods);

  const unsigned threads = a.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : a.threads;
  std::cerr << "campaign: " << config.total_instances() << " instances (" << config.instances << " per L) x "
            << config.methods.size() << (config.methods.size() == 1 ? " method" : " methods") << ", seed "
            << config.seed << ", shard " << verify::to_string(shard) << ", " << threads
            << (threads == 1 ? " thread" : " threads") << " -> " << out.string() << '\n';

  const bool terminal = !a.no_progress && ::isatty(STDERR_FILENO) == 1;
  verify::ProgressMeter meter(std::cerr, terminal);
  verify::ProgressSnapshot last;
  verify::CampaignRunOptions options;
  options.threads = threads;
  options.shard = shard;
  options.resume = a.resume;
  options.stop = &g_interrupted;
  if (!a.no_progress) {
    options.on_progress = [&](const verify::ProgressSnapshot& s) {
      last = s;
      meter.update(s);
    };
  }
  options.on_warning = [&](const std::string& message) { meter.note("warning: " + message); };

  ensure_folder(out);
  verify::CampaignOutcome outcome;
  {
    const InterruptGuard guard;
    outcome = verify::run_campaign(config, out, runners, options);
  }
  if (!a.no_progress && last.total > 0) meter.finish(last);
  if (outcome.pairs_resumed > 0) {
    std::cerr << "resumed: " << outcome.pairs_resumed << " pairs were already done\n";
  }
  print_summary(out);
  std::cout << "rows: " << outcome.pairs_done << " of " << outcome.pairs_total
            << (outcome.failures ? " (" + std::to_string(outcome.failures) + " failed: status limit or error)" : "")
            << "\nwrote " << (out / "results.csv").string() << " and " << (out / "summary.json").string() << '\n';
  if (outcome.interrupted) {
    std::cerr << "interrupted: every completed row is kept; continue with the same command and --resume\n";
    throw InterruptedError(128 + g_signal.load());
  }
}

void run_merge_command(const MergeArgs& a) {
  std::vector<fs::path> dirs(a.shards.begin(), a.shards.end());
  const verify::CampaignOutcome outcome = verify::merge_campaigns(
      dirs, a.out, [](const std::string& m) { std::cerr << "warning: " << m << '\n'; }, [&] { ensure_folder(a.out); });
  print_summary(a.out);
  std::cout << "merged " << dirs.size() << " shard folders: " << outcome.pairs_done << " of " << outcome.pairs_total
            << " rows" << (outcome.complete ? "" : " (incomplete)") << "\nwrote "
            << (fs::path(a.out) / "results.csv").string() << " and " << (fs::path(a.out) / "summary.json").string()
            << '\n';
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto args = std::make_shared<CampaignArgs>();
  auto merge = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("campaign", "run every method on seeded random instances: CSV rows and a summary");
  cmd->require_subcommand(0, 1);
  cmd->add_option("--config", args->config_file,
                  "campaign JSON (the keys of DIR/campaign.json); options below override");
  args->o_instances = cmd->add_option("--instances", args->instances, "instances per station count (default 20)")
                          ->check(positive_number());
  args->o_stations = cmd->add_option("--stations", args->stations, "station counts L1,L2,... (default 10,20)")
                         ->delimiter(',')
                         ->check(positive_number());
  args->o_layout =
      cmd->add_option("--layout", args->layout, "uniform (default) or hex")->check(CLI::IsMember({"uniform", "hex"}));
  args->o_radius =
      cmd->add_option("--radius", args->radius, "coverage radius, m (default 500)")->check(positive_number());
  args->o_seed = cmd->add_option("--seed", args->seed, "campaign seed (default 1)");
  std::string known;
  for (const std::string& n : verify::MethodRunners::standard({}).names()) known += (known.empty() ? "" : ", ") + n;
  args->o_methods = cmd->add_option("--methods", args->methods,
                                    "methods to run, comma separated (default paper; known: " + known + ")")
                        ->delimiter(',');
  cmd->add_option("--threads", args->threads, "worker threads; 0: one per core")->capture_default_str();
  args->o_shard = cmd->add_option("--shard", args->shard, "run the slice i/n: instances with index % n == i");
  cmd->add_flag("--resume", args->resume, "continue the campaign in DIR, skipping completed (instance, method) pairs");
  cmd->add_flag("--no-progress", args->no_progress, "no progress display");
  cmd->add_option("--out", args->out, "output folder (campaign.json, results.csv, summary.json)");
  args->outage.add_to(*cmd);

  CLI::App* m = cmd->add_subcommand("merge", "combine shard folders into one result, as an unsharded run");
  m->add_option("shards", merge->shards, "shard folders")->required()->check(CLI::ExistingDirectory);
  m->add_option("--out", merge->out, "output folder")->required();
  m->callback([merge] { run_merge_command(*merge); });

  cmd->callback([args, m] {
    if (m->parsed()) return;
    run_campaign_command(*args);
  });
}

}  // namespace cellfly::cli
