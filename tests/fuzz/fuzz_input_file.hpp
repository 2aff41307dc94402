#pragma once
// For fuzz targets whose parser reads a path: the input written to a per-process file (in
// /dev/shm when it exists, so no disk I/O per input).
#include <unistd.h>

#include <cstdio>
#include <string>

namespace hri::fuzz {

inline const std::string& inputPath(const char* suffix) {
  static const std::string path = [&] {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/hri-fuzz-" + std::to_string(getpid()) + suffix;
  }();
  return path;
}

inline const std::string& writeInput(const std::uint8_t* data, std::size_t size,
                                     const char* suffix) {
  const std::string& path = inputPath(suffix);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f != nullptr) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace hri::fuzz
