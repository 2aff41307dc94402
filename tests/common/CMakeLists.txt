# tests for common/
hri_add_test(hri_protocol_test
  SOURCES protocol/crc_test.cpp protocol/plan_codec_test.cpp protocol/canopen_test.cpp
          protocol/bus_budget_test.cpp protocol/decoder_robustness_test.cpp
  LIBS hri_protocol)

# libFuzzer target for the plan reassembler and the CANopen parsers: built only with clang
# (ctest runs it for a fixed number of iterations).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND NOT HRI_SANITIZE)
  # The protocol sources are compiled into the fuzzer itself so that they carry the coverage
  # instrumentation that guides libFuzzer (linking the plain library would leave it blind).
  get_target_property(protocol_sources hri_protocol SOURCES)
  list(TRANSFORM protocol_sources PREPEND ${PROJECT_SOURCE_DIR}/common/)
  add_executable(hri_protocol_fuzz protocol/protocol_fuzz.cpp ${protocol_sources})
  target_compile_options(hri_protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(hri_protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(hri_protocol_fuzz PRIVATE hri_common hri_warnings)
  add_test(NAME hri_protocol_fuzz COMMAND hri_protocol_fuzz -runs=200000 -seed=1)
  set_tests_properties(hri_protocol_fuzz PROPERTIES LABELS "unit;fuzz")
endif()
target_include_directories(hri_protocol_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET hri_protocol_fuzz)
  target_include_directories(hri_protocol_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# common/transport (not on bare-metal targets)
if(TARGET hri_transport AND TARGET hri_loopback_bus)
  add_subdirectory(transport)
endif()
