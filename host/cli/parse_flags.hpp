#pragma once
// CLI11 parsing for every host and hil program: help prints and exits 0, any bad flag (unknown,
// missing value, failed range check) prints "<program>: error: ..." and exits 2 (CLI11's own
// exit codes, e.g. 105 for a failed check, are not the project's).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

namespace hri::cli {

inline constexpr int kExitBadFlags = 2;

// Returns the exit code to return at once (help printed, or bad flags), or nullopt to go on.
inline std::optional<int> parseOrExit(CLI::App& cli, int argc, char** argv) {
  const std::string name =
      cli.get_name().empty() ? std::string(argc > 0 ? argv[0] : "") : cli.get_name();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(cli.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(cli.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    std::fprintf(stderr, "run '%s --help' for usage\n", name.c_str());
    return kExitBadFlags;
  }
  return std::nullopt;
}

}  // namespace hri::cli
