// libFuzzer: the LSTM weights file loader (docs/prediction.md format).
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "prediction/lstm_weights_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = hri::fuzz::writeInput(data, size, ".weights");
  hri::prediction::lstm::ModelFile m;
  const hri::prediction::lstm::LoadResult r = hri::prediction::lstm::loadModelFile(path, &m);
  if (r.ok == !r.error.empty()) std::abort();
  return 0;
}
