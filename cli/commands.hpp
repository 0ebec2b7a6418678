#pragma once

#include <CLI/CLI.hpp>

namespace cellfly::cli {

// Each subcommand registers its options and its callback on the app.
void add_plan_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_tradeoff_command(CLI::App& app);
void add_campaign_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_methods_command(CLI::App& app);
void add_link_command(CLI::App& app);
void add_import_command(CLI::App& app);

}  // namespace cellfly::cli
