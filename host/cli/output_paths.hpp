#pragma once
// Output paths given on the command line (host and hil programs) are checked before a run starts:
// a folder that does not exist (a typo) fails at once with exit 2 instead of after the run, or
// silently (--log).
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace hri::cli {

// "" when path is empty or can be written as a file: its folder exists and it is not a folder.
inline std::string checkOutputFile(const std::string& flag, const std::string& path) {
  if (path.empty()) return {};
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    return flag + " " + path + ": folder '" + parent.string() + "' does not exist";
  }
  if (fs::is_directory(p, ec)) return flag + " " + path + ": is a folder, expected a file name";
  return {};
}

// "" when path is empty, an existing folder, or a folder that can be created (its parent exists).
inline std::string checkOutputFolder(const std::string& flag, const std::string& path) {
  if (path.empty()) return {};
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (fs::exists(p, ec)) {
    return fs::is_directory(p, ec)
               ? std::string()
               : flag + " " + path + ": a file of that name exists, expected a folder";
  }
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    return flag + " " + path + ": folder '" + parent.string() + "' does not exist";
  }
  return {};
}

// Prints the first failed check as "<program>: error: <message>"; true when one failed.
inline bool badOutputPath(const std::string& program, std::initializer_list<std::string> checks) {
  for (const std::string& message : checks) {
    if (!message.empty()) {
      std::fprintf(stderr, "%s: error: %s\n", program.c_str(), message.c_str());
      return true;
    }
  }
  return false;
}

}  // namespace hri::cli
