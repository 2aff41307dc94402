// libFuzzer: the TUM RGB-D list parser (rgb.txt / depth.txt: "timestamp path" lines).
#include <cmath>
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "perception/tum_sequence_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = hri::fuzz::writeInput(data, size, ".txt");
  std::vector<hri::perception::TumEntry> entries;
  const hri::perception::Status s = hri::perception::parseTumList(path, entries);
  if (s.ok()) {
    for (const auto& e : entries) {
      if (!std::isfinite(e.t) || e.path.empty()) std::abort();
    }
  }
  return 0;
}
