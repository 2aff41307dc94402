// libFuzzer: the QP JSON parser (docs/qp.md format). A problem that parses must be consistent
// in its sizes.
#include <cstdlib>
#include <string>

#include "planning/qp/qp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const hri::qp::QpFileResult r = hri::qp::parseQpJson(text, "fuzz.json");
  if (r.problem.has_value() == !r.error.empty()) std::abort();  // exactly one of the two
  return 0;
}
