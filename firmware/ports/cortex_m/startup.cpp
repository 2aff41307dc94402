// Reset handler and vector table for a Cortex-M4F without an RTOS: enable the FPU before any
// compiled code runs, copy .data, zero .bss, run the static constructors, call main(),
// and report its result through semihosting. Symbols come from mps2_an386.ld.
#include <cstdint>

#include "firmware/ports/cortex_m/semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
using InitFunction = void (*)();
extern InitFunction __init_array_start[], __init_array_end[];

int main();
void Reset_Handler();
[[noreturn]] void hri_cortex_m_start();
[[noreturn]] void Fault_Handler();
}

// Enables the FPU first, in assembly: with -mfloat-abi=hard the compiler may use the FPU in any
// C++ function (even to copy memory), so no compiled code may run before CPACR grants access to
// coprocessors 10 and 11 (bits 20-23 of CPACR at 0xE000ED88); dsb/isb make it take effect.
extern "C" __attribute__((naked, used)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n\t"
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #(0xF << 20)\n\t"
      "str r1, [r0]\n\t"
      "dsb\n\t"
      "isb\n\t"
      "b hri_cortex_m_start\n\t");
}

extern "C" __attribute__((used, noreturn)) void hri_cortex_m_start() {
  const std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  hri::firmware::cortex_m::semihostExit(main());
}

extern "C" void Fault_Handler() {
  hri::firmware::cortex_m::semihostWrite(
      "FAULT: hard fault / NMI / memory management / bus / usage\n");
  hri::firmware::cortex_m::semihostExit(3);
}

// Initial stack pointer, reset, then NMI, HardFault, MemManage, BusFault, UsageFault.
__attribute__((section(".isr_vector"), used)) const void* const kVectorTable[8] = {
    &__stack_top,
    reinterpret_cast<const void*>(&Reset_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    reinterpret_cast<const void*>(&Fault_Handler),
    nullptr,
};
