#include "firmware/ports/linux/command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <hri/common/range_check.hpp>

namespace hri::firmware::linux_port {
namespace {

bool takesValue(FlagKind k) {
  return k == FlagKind::kText || k == FlagKind::kNumber || k == FlagKind::kInteger;
}

// Stores value into the flag's variable; false with the reason in error.
bool store(FlagSpec& s, const char* value, char* error, std::size_t size) {
  switch (s.kind) {
    case FlagKind::kText: {
      const std::size_t len = std::strlen(value);
      if (len + 1 > s.text_capacity) {
        std::snprintf(error, size, "%s: '%s' is longer than %zu characters", s.name, value,
                      s.text_capacity - 1);
        return false;
      }
      std::memcpy(s.text, value, len + 1);
      return true;
    }
    case FlagKind::kNumber: {
      char* end = nullptr;
      const double v = std::strtod(value, &end);
      if (end == value || *end != '\0' || !std::isfinite(v)) {
        std::snprintf(error, size, "%s: '%s' is not a number", s.name, value);
        return false;
      }
      if (!hri::inRange(v, s.min, s.max)) {
        std::snprintf(error, size, "%s: %s is out of range [%g, %g]", s.name, value, s.min, s.max);
        return false;
      }
      *s.number = v;
      return true;
    }
    case FlagKind::kInteger: {
      char* end = nullptr;
      errno = 0;
      const long v = std::strtol(value, &end, 10);
      if (end == value || *end != '\0' || errno == ERANGE) {
        std::snprintf(error, size, "%s: '%s' is not an integer", s.name, value);
        return false;
      }
      if (!hri::inRange(static_cast<double>(v), s.min, s.max)) {
        std::snprintf(error, size, "%s: %s is out of range [%g, %g]", s.name, value, s.min, s.max);
        return false;
      }
      *s.integer = static_cast<int>(v);
      return true;
    }
    case FlagKind::kSwitch:
    case FlagKind::kRemoved:
      break;
  }
  return false;
}

}  // namespace

FlagSpec FlagSpec::toggle(const char* name, bool* value, const char* help) {
  FlagSpec s;
  s.name = name;
  s.help = help;
  s.kind = FlagKind::kSwitch;
  s.switch_value = value;
  return s;
}

FlagSpec FlagSpec::real(const char* name, const char* value_name, double* value, double min,
                        double max, const char* help) {
  FlagSpec s;
  s.name = name;
  s.value_name = value_name;
  s.help = help;
  s.kind = FlagKind::kNumber;
  s.number = value;
  s.min = min;
  s.max = max;
  return s;
}

FlagSpec FlagSpec::whole(const char* name, const char* value_name, int* value, int min, int max,
                         const char* help) {
  FlagSpec s;
  s.name = name;
  s.value_name = value_name;
  s.help = help;
  s.kind = FlagKind::kInteger;
  s.integer = value;
  s.min = min;
  s.max = max;
  return s;
}

FlagSpec FlagSpec::removed(const char* name, const char* message) {
  FlagSpec s;
  s.name = name;
  s.help = message;
  s.kind = FlagKind::kRemoved;
  return s;
}

ParseStatus parseFlags(int argc, char** argv, FlagSpec* specs, std::size_t n, char* error,
                       std::size_t error_size) {
  for (std::size_t k = 0; k < n; ++k) specs[k].given = false;
  auto bad = [&](const char* format, const char* a, const char* b) {
    std::snprintf(error, error_size, format, a, b);
    return ParseStatus::kBadInput;
  };
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "--help") == 0) return ParseStatus::kHelp;
    if (std::strncmp(arg, "--", 2) != 0) return bad("unexpected argument '%s'%s", arg, "");
    // --name=value: the name is the part before '='.
    const char* eq = std::strchr(arg, '=');
    const std::size_t name_len =
        eq != nullptr ? static_cast<std::size_t>(eq - arg) : std::strlen(arg);
    FlagSpec* spec = nullptr;
    for (std::size_t k = 0; k < n && spec == nullptr; ++k) {
      if (std::strlen(specs[k].name) == name_len &&
          std::strncmp(specs[k].name, arg, name_len) == 0) {
        spec = &specs[k];
      }
    }
    if (spec == nullptr) {
      char name[64];
      std::snprintf(name, sizeof name, "%.*s", static_cast<int>(name_len < 60 ? name_len : 60),
                    arg);
      return bad("unknown flag '%s'%s", name, "");
    }
    if (spec->kind == FlagKind::kRemoved) return bad("%s: %s", spec->name, spec->help);
    if (spec->given) return bad("%s given more than once%s", spec->name, "");
    spec->given = true;
    if (spec->kind == FlagKind::kSwitch) {
      if (eq != nullptr) return bad("%s takes no value (got '%s')", spec->name, eq + 1);
      *spec->switch_value = true;
      continue;
    }
    const char* value = nullptr;
    if (eq != nullptr) {
      value = eq + 1;
    } else if (i + 1 < argc && std::strncmp(argv[i + 1], "--", 2) != 0) {
      value = argv[++i];
    }
    if (value == nullptr || value[0] == '\0') {
      return bad("%s needs a value (%s)", spec->name, spec->value_name);
    }
    if (!store(*spec, value, error, error_size)) return ParseStatus::kBadInput;
  }
  return ParseStatus::kOk;
}

int parseFlagsOrExitCode(const char* program, const char* synopsis, int argc, char** argv,
                         FlagSpec* specs, std::size_t n) {
  char error[512];
  switch (parseFlags(argc, argv, specs, n, error, sizeof error)) {
    case ParseStatus::kHelp:
      printFlagHelp(stdout, synopsis, specs, n);
      return 0;
    case ParseStatus::kBadInput:
      std::fprintf(stderr, "%s: %s (see --help)\n", program, error);
      return 2;
    case ParseStatus::kOk:
      break;
  }
  return -1;
}

void printFlagHelp(std::FILE* out, const char* synopsis, const FlagSpec* specs, std::size_t n) {
  std::fprintf(out, "usage: %s\n", synopsis);
  for (std::size_t k = 0; k < n; ++k) {
    const FlagSpec& s = specs[k];
    if (s.kind == FlagKind::kRemoved) continue;
    char head[48];
    std::snprintf(head, sizeof head, "%s%s%s", s.name, takesValue(s.kind) ? " " : "",
                  takesValue(s.kind) ? s.value_name : "");
    std::fprintf(out, "  %-24s %s\n", head, s.help);
  }
  std::fprintf(out, "  %-24s %s\n", "-h, --help", "print this help and exit");
}

}  // namespace hri::firmware::linux_port
