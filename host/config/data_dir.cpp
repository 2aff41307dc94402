#include "config/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace hri::config {

std::string dataDir() {
  if (const char* env = std::getenv("HRI_DATA_DIR"); env != nullptr && env[0] != '\0') return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return "share/hri-motion";
  return (exe.parent_path().parent_path() / "share" / "hri-motion").string();
}

std::string dataPath(const std::string& relative) {
  return dataDir() + "/" + relative;
}

}  // namespace hri::config
