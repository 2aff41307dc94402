# tests/ mirrors the source tree. Labels: unit, bench, (later) hil, cross.
find_package(GTest REQUIRED)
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
endif()
add_subdirectory(common)
add_subdirectory(firmware)
add_subdirectory(hil)
