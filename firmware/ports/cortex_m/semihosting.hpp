#pragma once
// Arm semihosting (the debugger / qemu services a BKPT 0xAB): console output and exit status.
// qemu-system-arm -semihosting-config enable=on,target=native forwards them to its own console
// and exit code. A board without a debugger attached must not call these (BKPT would halt).
#include <cstdint>

namespace hri::firmware::cortex_m {

void semihostWrite(const char* text);  // SYS_WRITE0: a NUL-terminated string
void semihostWriteUnsigned(std::uint32_t value);
[[noreturn]] void semihostExit(int code);  // SYS_EXIT_EXTENDED: qemu exits with `code`

}  // namespace hri::firmware::cortex_m
