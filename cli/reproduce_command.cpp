#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cellfly/core/scenario_json.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "reproduce/reproduce_context.hpp"

namespace cellfly::cli {

namespace {

struct ReproduceArgs {
  std::string out;
  std::string scenario;
  std::uint64_t seed = 2026;
  bool quick = false;
};

void record(std::string& summary, const std::string& heading, const reproduce::FigureOutput& f) {
  summary += "## " + heading + "\n\n";
  for (const std::string& file : f.files) summary += "- " + file + "\n";
  summary += "\n" + f.summary + "\n";
  for (const std::string& file : f.files) std::cout << "wrote " << file << '\n';
}

void run_reproduce(const ReproduceArgs& a) {
  reproduce::Context ctx;
  ctx.out = a.out;
  ctx.seed = a.seed;
  ctx.quick = a.quick;
  const std::string path = a.scenario.empty() ? (scenarios_dir() / "default.json").string() : a.scenario;
  ctx.scenario = read_scenario(path);
  ctx.map_name = ctx.scenario.name.empty() ? std::filesystem::path(path).stem().string() : ctx.scenario.name;
  ensure_folder(ctx.out);
  const auto t0 = std::chrono::steady_clock::now();

  std::string summary = "# cellfly reproduce: measured values\n\nscenario: " + path + "; seed " +
                        std::to_string(a.seed) + (a.quick ? "; quick" : "") +
                        "; exact method: " + reproduce::exact_method() + "\n\n";
  record(summary, "Fig. 7-8", reproduce::sequences_figure(ctx));
  record(summary, "Fig. 9-10", reproduce::quantisation_figures(ctx));
  const std::vector<reproduce::InstanceRun> runs = reproduce::run_instances(ctx);
  record(summary, "Fig. 11", reproduce::iterations_figure(ctx, runs));
  record(summary, "Fig. 12 and Table 3", reproduce::all_methods_figure(ctx));
  record(summary, "Fig. 13", reproduce::tradeoff_figure(ctx));
  record(summary, "Gap to the exact optimum", reproduce::gap_figure(ctx, runs));
  record(summary, "Runtime vs L", reproduce::runtime_figure(ctx));
  record(summary, "Mission time vs the outage limit", reproduce::outage_figure(ctx));
  write_text((ctx.out / "summary.md").string(), summary);
  std::cout << "wrote summary.md ("
            << reproduce::fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1)
            << " s)\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd =
      app.add_subcommand("reproduce", "the paper's figures and tables as SVG/CSV, plus the exact-optimum audit");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--scenario", args->scenario, "map for Fig. 7-10, 12, 13 (default: bundled default.json)");
  cmd->add_option("--seed", args->seed, "seed of the random instances")->capture_default_str();
  cmd->add_flag("--quick", args->quick, "fewer random instances (for tests)");
  cmd->callback([args] { run_reproduce(*args); });
}

}  // namespace cellfly::cli
