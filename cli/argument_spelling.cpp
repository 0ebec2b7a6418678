#include "argument_spelling.hpp"

#include <string>
#include <vector>

#include "cellfly/core/text/nearest_name.hpp"
#include "cli_support.hpp"

namespace cellfly::cli {

namespace {

std::vector<std::string> long_option_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  }
  return names;
}

}  // namespace

void check_spelling(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return;
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return;
  std::vector<std::string> commands;
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands({})) {
    commands.push_back(sub->get_name());
    if (sub->get_name() == first) command = sub;
  }
  if (command == nullptr) {
    std::string known;
    for (const std::string& c : commands) known += (known.empty() ? "" : ", ") + c;
    throw UsageError("unknown command \"" + first + "\"" + core::did_you_mean_text(first, commands) +
                     " (commands: " + known + ")");
  }
  // Down nested commands ("campaign merge"): a word naming a subcommand of the current one.
  std::vector<std::string> options = long_option_names(*command);
  std::string path = first;
  int i = 2;
  for (; i < argc; ++i) {
    const CLI::App* nested = nullptr;
    for (const CLI::App* sub : command->get_subcommands({})) nested = sub->get_name() == argv[i] ? sub : nested;
    if (nested == nullptr) break;
    command = nested;
    path += " " + command->get_name();
    const std::vector<std::string> more = long_option_names(*command);
    options.insert(options.end(), more.begin(), more.end());
  }
  for (; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (word.size() < 3 || word.compare(0, 2, "--") != 0) continue;
    const std::string name = word.substr(0, word.find('='));
    bool known = false;
    for (const std::string& o : options) known = known || o == name;
    if (known) continue;
    throw UsageError("unknown option " + name + " for " + path + core::did_you_mean_text(name, options) + " (cellfly " +
                     path + " --help lists them)");
  }
}

}  // namespace cellfly::cli
