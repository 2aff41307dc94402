#include "app/behaviours_option.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "app/command.hpp"
#include "planning/behaviour.hpp"

namespace hri::app {

int applyBehavioursOption(int& argc, char** argv) {
  constexpr const char* kFlag = "--behaviours";
  const std::size_t flag_len = std::strlen(kFlag);
  std::string path;
  bool given = false;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool separate = std::strcmp(a, kFlag) == 0;
    const bool joined = std::strncmp(a, kFlag, flag_len) == 0 && a[flag_len] == '=';
    if (!separate && !joined) {
      argv[out++] = argv[i];
      continue;
    }
    if (given) {
      std::fprintf(stderr, "hri: error: --behaviours given twice\n");
      return kExitBadInput;
    }
    given = true;
    if (joined) {
      path = a + flag_len + 1;
    } else if (i + 1 < argc) {
      path = argv[++i];
    }
    if (path.empty()) {
      std::fprintf(stderr, "hri: error: --behaviours needs a file (behaviours.toml format)\n");
      return kExitBadInput;
    }
  }
  argc = out;
  argv[argc] = nullptr;
  if (!given) return 0;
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
