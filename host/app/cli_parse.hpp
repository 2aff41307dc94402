#pragma once
// CLI11 glue shared by the subcommands: parse, and map every parse error to exit code 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>

#include "app/command.hpp"

namespace hri::app {

// Returns an exit code to return immediately (help printed, or bad flags), or nullopt to go on.
inline std::optional<int> parseOrExit(CLI::App& cli, int argc, char** argv) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::fputs(cli.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", cli.get_name().c_str(), e.what());
    std::fprintf(stderr, "run '%s --help' for usage\n", cli.get_name().c_str());
    return kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace hri::app
