#include <iostream>

#include <CLI/CLI.hpp>

#include "cellfly/core/io/atomic_file.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/huge_pages.hpp"
#include "argument_spelling.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cellfly::geometry::restart_with_huge_page_malloc(argv);
  CLI::App app{"cellfly: minimum-time trajectories for cellular-connected UAVs, with exact verification"};
  app.set_version_flag("--version", std::string("cellfly ") + CELLFLY_VERSION);
  app.require_subcommand(1);
  cellfly::cli::add_plan_command(app);
  cellfly::cli::add_demo_command(app);
  cellfly::cli::add_verify_command(app);
  cellfly::cli::add_tradeoff_command(app);
  cellfly::cli::add_campaign_command(app);
  cellfly::cli::add_reproduce_command(app);
  cellfly::cli::add_generate_command(app);
  cellfly::cli::add_check_command(app);
  cellfly::cli::add_methods_command(app);
  cellfly::cli::add_link_command(app);
  cellfly::cli::add_import_command(app);
  try {
    cellfly::cli::check_spelling(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cellfly::cli::kExitBadInput;
  } catch (const cellfly::core::ScenarioError& e) {
    std::cerr << "cellfly: error: " << e.what() << '\n';
    return cellfly::cli::kExitBadInput;
  } catch (const cellfly::cli::UsageError& e) {
    std::cerr << "cellfly: error: " << e.what() << '\n';
    return cellfly::cli::kExitBadInput;
  } catch (const cellfly::core::OutputError& e) {
    std::cerr << "cellfly: error: " << e.what() << '\n';
    return cellfly::cli::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "cellfly: error: " << e.what() << '\n';
    return cellfly::cli::kExitBadInput;
  } catch (const cellfly::cli::InterruptedError& e) {
    return e.exit_code();
  } catch (const cellfly::core::LimitError& e) {
    std::cerr << "cellfly: error: " << e.what() << '\n';
    return cellfly::cli::kExitLimit;
  } catch (const std::exception& e) {
    std::cerr << "cellfly: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
