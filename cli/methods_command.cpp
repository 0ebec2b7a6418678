#include <iostream>
#include <memory>
#include <sstream>

#include "cellfly/core/method_description.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace cellfly::cli {

namespace {

struct MethodsArgs {
  bool markdown = false;
};

const char* parameter_kind_name(core::ParameterKind kind) {
  switch (kind) {
    case core::ParameterKind::Real: return "real";
    case core::ParameterKind::Count: return "integer";
    case core::ParameterKind::Switch: return "switch";
    case core::ParameterKind::Choice: return "choice";
  }
  return "";
}

// How the parameter is given on the command line: a switch that is on by default is turned off.
std::string cli_usage(const core::ParameterSpec& p) {
  if (p.kind == core::ParameterKind::Switch) return p.cli_flag();
  return p.cli_flag() + " " + (p.kind == core::ParameterKind::Choice ? "WORD" : "N");
}

std::string methods_text() {
  std::ostringstream os;
  for (const core::MethodDescription& m : core::method_descriptions()) {
    os << m.name << ": " << m.summary << '\n';
    for (const core::ParameterSpec& p : m.parameters) {
      os << "  " << cli_usage(p) << "  (" << p.name << ", " << parameter_kind_name(p.kind) << ", default "
         << core::to_string(p.default_value) << ", " << p.range_text() << ")  " << p.help << '\n';
    }
  }
  return os.str();
}

std::string methods_markdown() {
  std::ostringstream os;
  os << "| method | parameter | flag | type | default | range | meaning |\n";
  os << "|---|---|---|---|---|---|---|\n";
  for (const core::MethodDescription& m : core::method_descriptions()) {
    if (m.parameters.empty()) {
      os << "| `" << m.name << "` | (none) | | | | | |\n";
      continue;
    }
    for (const core::ParameterSpec& p : m.parameters) {
      os << "| `" << m.name << "` | `" << p.name << "` | `" << cli_usage(p) << "` | " << parameter_kind_name(p.kind)
         << " | " << core::to_string(p.default_value) << " | " << p.range_text() << " | " << p.help << " |\n";
    }
  }
  return os.str();
}

}  // namespace

void add_methods_command(CLI::App& app) {
  auto args = std::make_shared<MethodsArgs>();
  CLI::App* cmd = app.add_subcommand("methods", "list the planning methods and their parameters");
  cmd->add_flag("--markdown", args->markdown, "print the table of docs/methods.md (Markdown) instead");
  cmd->callback([args] { std::cout << (args->markdown ? methods_markdown() : methods_text()); });
}

}  // namespace cellfly::cli
