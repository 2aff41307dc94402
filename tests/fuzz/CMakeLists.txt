# libFuzzer targets for every decoder and file parser (docs/benchmarks.md "Fuzzing"): clang only,
# -DHRI_BUILD_FUZZERS=ON. Each target compiles the parser's own sources with the fuzzer's
# coverage instrumentation (linking the plain library would leave libFuzzer blind) plus ASan +
# UBSan. ctest (label fuzz) runs each for a fixed time from its seed corpus; the long run is a
# documented command (HRI_FUZZ_SECONDS sets the ctest budget).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HRI_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
endif()
set(HRI_FUZZ_SECONDS 10 CACHE STRING "ctest budget per fuzz target, seconds")
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_custom_target(hri_fuzzers)

# hri_add_fuzzer(NAME SOURCES a.cpp ... [LIBS lib ...] [SEEDS dir ...])
function(hri_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;SEEDS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(${name} PRIVATE ${F_LIBS} hri_common hri_warnings)
  add_dependencies(hri_fuzzers ${name})
  # Corpus: a writable folder in the build tree, then the shipped seeds (read only).
  set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${HRI_FUZZ_SECONDS} -seed=1 -print_final_stats=1
                   -timeout=10 -rss_limit_mb=2048 ${corpus} ${F_SEEDS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

set(src ${PROJECT_SOURCE_DIR})
get_target_property(protocol_sources hri_protocol SOURCES)
list(TRANSFORM protocol_sources PREPEND ${src}/common/)
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
# common/ and the firmware core compiled once with the coverage instrumentation, shared by the
# targets that fuzz them.
add_library(hri_fuzz_core OBJECT ${protocol_sources}
  ${src}/firmware/core/drive_manager.cpp ${src}/firmware/core/emcy_producer.cpp
  ${src}/firmware/core/executor_node.cpp ${src}/firmware/core/joint_velocity_executor.cpp
  ${src}/firmware/core/plan_transfer_reporter.cpp)
target_compile_options(hri_fuzz_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined)
target_include_directories(hri_fuzz_core PUBLIC ${src} ${src}/firmware)
target_link_libraries(hri_fuzz_core PUBLIC hri_common PRIVATE hri_warnings)

# Frames into every CAN parser and the reassembler (the harness of tests/common/protocol).
hri_add_fuzzer(hri_protocol_fuzz
  SOURCES ${src}/tests/common/protocol/protocol_fuzz.cpp LIBS hri_fuzz_core)
hri_add_fuzzer(fuzz_plan_codec SOURCES fuzz_plan_codec.cpp LIBS hri_fuzz_core
  SEEDS ${seeds}/plan_codec)
hri_add_fuzzer(fuzz_executor_messages SOURCES fuzz_executor_messages.cpp LIBS hri_fuzz_core
  SEEDS ${seeds}/executor_messages)
hri_add_fuzzer(fuzz_cia402 SOURCES fuzz_cia402.cpp LIBS hri_fuzz_core)
if(TARGET hri_executor_linux)
  hri_add_fuzzer(fuzz_executor_config
    SOURCES fuzz_executor_config.cpp ${src}/firmware/ports/linux/executor_config.cpp
    LIBS hri_executor_core SEEDS ${seeds}/executor_config)
  target_include_directories(fuzz_executor_config PRIVATE ${src}/firmware)
endif()
if(HRI_BUILD_HOST)
  find_package(nlohmann_json REQUIRED)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
  hri_add_fuzzer(fuzz_qp_file SOURCES fuzz_qp_file.cpp ${src}/host/planning/qp/qp_file.cpp
    LIBS hri_host_includes nlohmann_json::nlohmann_json Eigen3::Eigen
    SEEDS ${seeds}/qp_file ${src}/tests/data/qp/plane)
  hri_add_fuzzer(fuzz_lstm_weights
    SOURCES fuzz_lstm_weights.cpp ${src}/host/prediction/lstm_weights_file.cpp
            ${src}/host/prediction/lstm_network.cpp
    LIBS hri_host_includes Eigen3::Eigen SEEDS ${seeds}/lstm_weights)
  hri_add_fuzzer(fuzz_camera_calibration
    SOURCES fuzz_camera_calibration.cpp ${src}/host/perception/camera_calibration.cpp
    LIBS hri_host_includes Eigen3::Eigen opencv_core SEEDS ${seeds}/camera_calibration)
  target_include_directories(fuzz_camera_calibration SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  hri_add_fuzzer(fuzz_tum_list
    SOURCES fuzz_tum_list.cpp ${src}/host/perception/tum_sequence_reader.cpp
    LIBS hri_host_includes Eigen3::Eigen opencv_core opencv_imgcodecs SEEDS ${seeds}/tum_list)
  target_include_directories(fuzz_tum_list SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
