#include "firmware/ports/cortex_m/semihosting.hpp"

namespace hri::firmware::cortex_m {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t semihostCall(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihostWrite(const char* text) {
  semihostCall(kSysWrite0, text);
}

void semihostWriteUnsigned(std::uint32_t value) {
  char digits[11];
  int i = 10;
  digits[i] = '\0';
  do {
    digits[--i] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  semihostWrite(&digits[i]);
}

void semihostExit(int code) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
  semihostCall(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace hri::firmware::cortex_m
