# tests for common/
hri_add_test(hri_protocol_test
  SOURCES protocol/crc_test.cpp protocol/plan_codec_test.cpp protocol/canopen_test.cpp
          protocol/bus_budget_test.cpp protocol/decoder_robustness_test.cpp
  LIBS hri_protocol)

# The libFuzzer targets (this one's harness, protocol_fuzz.cpp, among them) are in tests/fuzz.
target_include_directories(hri_protocol_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET hri_protocol_fuzz)
  target_include_directories(hri_protocol_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# common/transport (not on bare-metal targets)
if(TARGET hri_transport AND TARGET hri_loopback_bus)
  add_subdirectory(transport)
endif()
