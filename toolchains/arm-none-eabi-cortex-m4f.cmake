# Bare-metal Cortex-M4F (single-precision FPU, hard-float ABI) with Debian gcc-arm-none-eabi and
# libstdc++-arm-none-eabi-newlib. Builds the firmware core and protocol, no exceptions, no RTTI,
# and the qemu test image (`cortex-m4f` preset; qemu-system-arm -M mps2-an386 runs it).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No OS to link a test program for: the compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(HRI_CORTEX_M_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${HRI_CORTEX_M_FLAGS} -ffunction-sections -fdata-sections")
# -fcallgraph-info=su: per-object call graph with frame sizes (.ci files) for
# tests/cmake/stack_depth.cmake, the static bound of the executor step's stack.
string(JOIN " " CMAKE_CXX_FLAGS_INIT ${HRI_CORTEX_M_FLAGS} -ffunction-sections -fdata-sections
       -fno-exceptions -fno-rtti -fno-threadsafe-statics -fcallgraph-info=su)
set(CMAKE_ASM_FLAGS_INIT "${HRI_CORTEX_M_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${HRI_CORTEX_M_FLAGS} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Eigen is header-only: the build machine's headers (fixed-size types only on this target).
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3Config.cmake of the build machine")
