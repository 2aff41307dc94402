cmake_minimum_required(VERSION 3.25)
project(hri_motion VERSION 0.1.0 LANGUAGES C CXX)

# --- what to build ---------------------------------------------------------------------------
# The host stack (planner, perception, prediction, CLI) needs Linux and Debian libraries; the
# firmware core and common/ build everywhere, down to a bare-metal Cortex-M.
option(HRI_BUILD_HOST "Build the host planner, perception, prediction and the hri CLI" ON)
option(HRI_BUILD_LINUX_PORTS "Build the Linux firmware port and hil programs" ON)
option(HRI_BUILD_TESTS "Build unit tests" ON)
option(HRI_BUILD_BENCHMARKS "Build Google Benchmark programs" ON)
option(HRI_BUILD_FUZZERS "Build the libFuzzer targets (clang only; tests/fuzz, ctest label fuzz)" OFF)
set(HRI_SANITIZE "" CACHE STRING "Sanitizers for host builds, e.g. address,undefined")
set(HRI_MARCH "" CACHE STRING "Value for -march= on host builds (empty: compiler default)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Installed layout: bin/, share/hri-motion/ (cmake/packaging.cmake). The build tree mirrors it
# (bin/ and share/hri-motion/), so the programs find their data the same way in both.
include(GNUInstallDirs)

# Every target of ours links hri_warnings; third-party code is not built with -Werror.
add_library(hri_warnings INTERFACE)
target_compile_options(hri_warnings INTERFACE -Wall -Wextra -Werror)
# GCC 12 reports array-bounds, maybe-uninitialized and use-after-free inside Eigen 3.4's inlined
# vector code at -O2/-O3 (known false positives: the packet loads of Vector3d, realloc in
# Memory.h). They are not errors of ours; AddressSanitizer/UBSan cover these classes at run time.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hri_warnings INTERFACE -Wno-array-bounds -Wno-maybe-uninitialized
                                                -Wno-use-after-free)
endif()

if(HRI_SANITIZE)
  add_compile_options(-fsanitize=${HRI_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HRI_SANITIZE})
  add_compile_definitions(HRI_SANITIZED=1)
endif()
# -march is for x86 host builds only; the cross presets (toolchains/) never set it.
if(HRI_MARCH AND NOT CMAKE_CROSSCOMPILING)
  add_compile_options(-march=${HRI_MARCH})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(HRI_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(common)
add_subdirectory(firmware)
# hil/ (CAN buses, simulated drives, loopback harness) needs an OS: not on bare-metal targets.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(host/cli)  # the hosted programs' flag helpers, hil/'s included
  add_subdirectory(host/candump)  # candump logs: hri run --log and hil/'s loopback bus
  add_subdirectory(hil)
endif()
if(HRI_BUILD_HOST)
  add_subdirectory(host)
endif()
if(HRI_BUILD_TESTS)
  add_subdirectory(tests)
endif()
include(cmake/packaging.cmake)
