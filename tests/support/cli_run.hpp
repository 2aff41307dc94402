#pragma once
// Runs the hri CLI (HRI_CLI, set by the test's CMake target) with arguments through the shell and
// returns its exit code and combined stdout + stderr: for end-to-end CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hri::test {

struct CliRun {
  int code;
  std::string out;
};

// Any program of the build (its path, e.g. from $<TARGET_FILE:...>) with arguments.
inline CliRun runProgram(const std::string& program, const std::string& args) {
  const std::string cmd = program + " " + args + " 2>&1";
  CliRun r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef HRI_CLI
inline CliRun runCli(const std::string& args) {
  return runProgram(HRI_CLI, args);
}
#endif

}  // namespace hri::test
