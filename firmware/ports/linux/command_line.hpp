#pragma once
// A small command-line parser for the Linux firmware programs, with no heap: flags are a table of
// FlagSpec that write into the caller's variables (text into fixed char buffers). Accepted forms:
// `--name value`, `--name=value`, `--switch`; `-h` / `--help`. Every error names the flag and
// what was wrong (unknown flag, missing value, not a number, out of range, too long, given twice,
// unexpected argument), so that the programs can print it and exit 2.
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace hri::firmware::linux_port {

enum class FlagKind : std::uint8_t { kSwitch, kText, kNumber, kInteger, kRemoved };

struct FlagSpec {
  const char* name = "";        // "--rate"
  const char* value_name = "";  // "HZ" in the help text
  const char* help = "";        // kRemoved: the error message (what to use instead)
  FlagKind kind = FlagKind::kSwitch;
  bool* switch_value = nullptr;
  char* text = nullptr;
  std::size_t text_capacity = 0;  // including the terminating NUL
  double* number = nullptr;
  int* integer = nullptr;
  double min = 0;
  double max = 0;
  bool given = false;  // set by parseFlags

  static FlagSpec toggle(const char* name, bool* value, const char* help);
  template <std::size_t N>
  static FlagSpec string(const char* name, const char* value_name, char (&buffer)[N],
                         const char* help) {
    FlagSpec s;
    s.name = name;
    s.value_name = value_name;
    s.help = help;
    s.kind = FlagKind::kText;
    s.text = buffer;
    s.text_capacity = N;
    return s;
  }
  static FlagSpec real(const char* name, const char* value_name, double* value, double min,
                       double max, const char* help);
  static FlagSpec whole(const char* name, const char* value_name, int* value, int min, int max,
                        const char* help);
  // A flag that no longer exists here: giving it is an error with this message.
  static FlagSpec removed(const char* name, const char* message);
};

enum class ParseStatus : std::uint8_t { kOk, kHelp, kBadInput };

// argv[0] is the program name. On kBadInput error[0..error_size) says what was wrong.
ParseStatus parseFlags(int argc, char** argv, FlagSpec* specs, std::size_t n, char* error,
                       std::size_t error_size);

// "usage: <synopsis>" and one line per flag.
void printFlagHelp(std::FILE* out, const char* synopsis, const FlagSpec* specs, std::size_t n);

// What a program's main does with parseFlags: prints the help (returns 0) or
// "<program>: <error> (see --help)" (returns 2); returns -1 when the program goes on.
int parseFlagsOrExitCode(const char* program, const char* synopsis, int argc, char** argv,
                         FlagSpec* specs, std::size_t n);

}  // namespace hri::firmware::linux_port
