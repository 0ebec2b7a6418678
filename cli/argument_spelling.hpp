#pragma once

#include <CLI/CLI.hpp>

namespace cellfly::cli {

/// Before CLI11 parses: an unknown subcommand, or an option ("--name" or "--name=value") that the
/// subcommand does not have, throws UsageError with one short line and a "did you mean" for a
/// near miss. CLI11's own message does not say what was meant.
void check_spelling(const CLI::App& app, int argc, const char* const* argv);

}  // namespace cellfly::cli
