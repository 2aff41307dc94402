#pragma once
// The last line of defence of every host and hil program's main: an exception that escaped the
// validation (a defect; the loaders and flag checks should have refused the input with a message)
// becomes exit 2 and a message instead of std::terminate and exit 134. Not for firmware (no
// exceptions there).
#include <cstdio>
#include <exception>

namespace hri::cli {

inline constexpr int kExitUncaught = 2;

template <class Body>
int guardedMain(const char* program, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s (unexpected exception; please report the input)\n", program,
                 e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: error: unexpected exception; please report the input\n", program);
  }
  return kExitUncaught;
}

}  // namespace hri::cli
