#pragma once
// One `hri` subcommand: a self-contained main (it parses its own flags with CLI11).
// Exit codes: 0 success, 1 the job ran but failed its checks, 2 bad input (flags, files).
namespace hri::app {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // argv[0] is "hri <name>"
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace hri::app
