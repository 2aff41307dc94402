#pragma once
// Start a program (no shell) with the default signal mask, optionally with stdout+stderr in a
// file, and wait for it. Used for trials (hri sim / hri run) and the analysis script (python3).
#include <sys/types.h>
#include <string>
#include <vector>

namespace hri::study {

// pid > 0 on success; -1 and error otherwise. output empty: inherit stdout/stderr.
pid_t spawnChild(const std::vector<std::string>& args, const std::string& output,
                 std::string& error);
// The exit code, or 128 + signal number if it was killed.
int waitChild(pid_t pid);

}  // namespace hri::study
