// libFuzzer: hri-executor's config file parser ("key = value" lines, fixed buffers), from text
// and through the file loader.
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_input_file.hpp"
#include "firmware/ports/linux/executor_config.hpp"

using namespace hri::firmware::linux_port;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);  // NUL-terminated copy
  ExecutorFileConfig c;
  char error[256];
  error[0] = '\0';
  if (!parseExecutorConfig(text.c_str(), c, error, sizeof error) && error[0] == '\0') {
    std::abort();  // a refusal always says why
  }
  if (std::strlen(error) >= sizeof error) std::abort();
  if (size > 0 && (data[0] & 1) != 0) {
    const std::string& path = hri::fuzz::writeInput(data, size, ".conf");
    (void)loadExecutorConfig(path.c_str(), c, error, sizeof error);
  }
  return 0;
}
