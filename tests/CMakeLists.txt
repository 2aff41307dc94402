# tests/ mirrors the source tree. Labels: unit, bench, (later) hil, cross.

# Link-time heap check (tests/cmake/check_no_heap_symbols.cmake) with the toolchain's nm:
# hri_add_heap_symbol_check(NAME MODE undefined|any FILES file ...) fails the test when one of the
# files names malloc/calloc/realloc/free, operator new/delete (or, in mode any, newlib's _sbrk and
# _malloc_r family even as definitions: what a fully linked bare-metal image must not contain).
function(hri_add_heap_symbol_check name)
  cmake_parse_arguments(C "" "MODE" "FILES" ${ARGN})
  string(JOIN "|" files ${C_FILES})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=${C_MODE} "-DFILES=${files}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cmake/check_no_heap_symbols.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "unit;link")
endfunction()

# The core libraries on every target (host native, aarch64, armhf, Cortex-M4F), and a canary
# library that does allocate, so that the check is seen to fail when it should.
add_library(hri_heap_canary STATIC support/heap_canary.cpp)
target_link_libraries(hri_heap_canary PRIVATE hri_warnings)
hri_add_heap_symbol_check(hri_core_libs_no_heap_symbols MODE undefined
  FILES $<TARGET_FILE:hri_protocol> $<TARGET_FILE:hri_executor_core>)
if(TARGET hri_transport)  # common/transport: heap-free since the candump logs left it
  hri_add_heap_symbol_check(hri_transport_no_heap_symbols MODE undefined
    FILES $<TARGET_FILE:hri_transport>)
endif()
hri_add_heap_symbol_check(hri_heap_check_catches_canary MODE undefined
  FILES $<TARGET_FILE:hri_heap_canary>)
# Passes only on the check's own finding (not on any failure, e.g. a missing script).
set_tests_properties(hri_heap_check_catches_canary PROPERTIES
                     PASS_REGULAR_EXPRESSION "heap symbols found \\(mode undefined\\):.*_Znw.*malloc")
# hri-executor (Linux): the linked dynamic executable. Its undefined references are what our code
# and the statically linked parts (our libraries, crt files) call in the shared libraries; none
# may be an allocator. glibc's and libstdc++'s own internal malloc use (stdio buffers, locale,
# the dynamic loader) happens inside libc.so / libstdc++.so, is not a reference of ours and is not
# seen here (docs/firmware.md). The canary executable shows the check fails on an executable that
# allocates. hri-executor-loopback (the in-process harness) allocates at start-up and is not
# checked. Run time: BusCycle.*, ExecutorLoop.* and PeriodicLoop.ExecutorLoopAllocatesNothing*.
if(TARGET hri_executor_bus_cycle)
  hri_add_heap_symbol_check(hri_executor_bus_cycle_no_heap_symbols MODE undefined
    FILES $<TARGET_FILE:hri_executor_bus_cycle>)
endif()
if(TARGET hri-executor)
  hri_add_heap_symbol_check(hri_executor_no_heap_symbols MODE undefined
    FILES $<TARGET_FILE:hri-executor>)
  add_executable(hri_heap_canary_exe support/heap_canary_main.cpp)
  target_link_libraries(hri_heap_canary_exe PRIVATE hri_heap_canary hri_warnings)
  hri_add_heap_symbol_check(hri_heap_check_catches_canary_executable MODE undefined
    FILES $<TARGET_FILE:hri_heap_canary_exe>)
  set_tests_properties(hri_heap_check_catches_canary_executable PROPERTIES
                       PASS_REGULAR_EXPRESSION "heap symbols found \\(mode undefined\\):.*_Znw")
endif()

# Bare metal: no GoogleTest; the firmware test image runs on qemu-system-arm instead.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(firmware/cortex_m)
  return()
endif()

if(CMAKE_CROSSCOMPILING)
  # No GoogleTest for the target architecture in Debian: build it from the sources libgtest-dev
  # ships, with the cross compiler (defines GTest::gtest, GTest::gmock, GTest::gtest_main).
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Counting operator new / malloc hooks (see support/allocation_counter.hpp). An OBJECT library so
# the replacement operators are always linked into the test executable.
add_library(hri_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(hri_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hri_allocation_counter PRIVATE hri_warnings)

# hri_add_test(NAME SOURCES a.cpp ... LIBS lib ... [LABELS unit ...])
function(hri_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
                                        hri_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
                             HRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HRI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # In cross build trees (aarch64, armhf) ctest runs these, and their discovery, through
  # CMAKE_CROSSCOMPILING_EMULATOR (qemu-user); the whole tree is the cross run, labels stay as
  # they are (CMake 3.25 flattens a list of labels given to gtest_discover_tests).
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}")
endfunction()

# hri_add_benchmark(NAME SOURCES a.cpp ... LIBS lib ...): a Google Benchmark program, also run
# briefly by ctest (label bench) so that it keeps working. Figures come from running it by hand.
function(hri_add_benchmark name)
  if(NOT HRI_BUILD_BENCHMARKS)
    return()
  endif()
  find_package(benchmark REQUIRED)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark hri_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE HRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(${name} PROPERTIES LABELS bench)
endfunction()

if(HRI_BUILD_HOST)
  add_subdirectory(host)
  add_subdirectory(dev)
endif()
add_subdirectory(common)
add_subdirectory(firmware)
if(TARGET hri_candump AND TARGET hri_loopback_bus)  # every hosted build, the cross ones too
  add_subdirectory(host/candump)
endif()
if(HRI_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
# hil/ is host-side test equipment: its tests run on the build machine only.
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(hil)
endif()
