#include "app/behaviours_option.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "app/command.hpp"
#include "planning/behaviour.hpp"

namespace hri::app {
namespace {
constexpr const char* kFlag = "--behaviours";

// "--behaviours" -> "", "--behaviours=F" -> "F", anything else -> nullptr.
const char* flagValue(const char* arg) {
  const std::size_t n = std::strlen(kFlag);
  if (std::strncmp(arg, kFlag, n) != 0) return nullptr;
  if (arg[n] == '\0') return "";
  return arg[n] == '=' ? arg + n + 1 : nullptr;
}
}  // namespace

int applyBehavioursOption(int& argc, char** argv) {
  std::string path;
  int consumed = 0;  // arguments taken from argv[1..]
  if (argc > 1 && flagValue(argv[1]) != nullptr) {
    path = flagValue(argv[1]);
    consumed = 1;
    if (path.empty() && argc > 2) {
      path = argv[2];
      consumed = 2;
    }
    if (path.empty()) {
      std::fprintf(stderr, "hri: error: --behaviours needs a file (behaviours.toml format)\n");
      return kExitBadInput;
    }
  }
  const int command = 1 + consumed;
  // campaign has a --behaviours flag of its own (the presets to run); for every other command
  // the flag after the command is this one in the wrong place.
  if (command < argc && std::strcmp(argv[command], "campaign") != 0) {
    for (int i = command + 1; i < argc; ++i) {
      if (flagValue(argv[i]) != nullptr) {
        std::fprintf(stderr,
                     "hri: error: --behaviours FILE goes before the command: hri --behaviours "
                     "FILE %s ...\n",
                     argv[command]);
        return kExitBadInput;
      }
    }
  }
  if (command < argc && flagValue(argv[command]) != nullptr) {
    std::fprintf(stderr, "hri: error: --behaviours given twice\n");
    return kExitBadInput;
  }
  if (consumed == 0) return 0;
  for (int i = 1; i + consumed <= argc; ++i) argv[i] = argv[i + consumed];
  argc -= consumed;
  std::string error;
  auto table = planning::loadBehavioursFile(path, error);
  if (!table) {
    std::fprintf(stderr, "hri: error: --behaviours: %s\n", error.c_str());
    return kExitBadInput;
  }
  planning::setActiveBehaviours(std::move(*table));
  return 0;
}

}  // namespace hri::app
