# tests for common/
hri_add_test(hri_protocol_test
  SOURCES protocol/crc_test.cpp protocol/plan_codec_test.cpp protocol/canopen_test.cpp
          protocol/bus_budget_test.cpp protocol/decoder_robustness_test.cpp
  LIBS hri_protocol)

# libFuzzer target for the plan reassembler and the CANopen parsers: built only with clang
# (ctest runs it for a fixed number of iterations).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND NOT HRI_SANITIZE)
  add_executable(hri_protocol_fuzz protocol/protocol_fuzz.cpp)
  target_compile_options(hri_protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(hri_protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(hri_protocol_fuzz PRIVATE hri_protocol hri_warnings)
  add_test(NAME hri_protocol_fuzz COMMAND hri_protocol_fuzz -runs=200000 -seed=1)
  set_tests_properties(hri_protocol_fuzz PROPERTIES LABELS "unit;fuzz")
endif()
target_include_directories(hri_protocol_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET hri_protocol_fuzz)
  target_include_directories(hri_protocol_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
