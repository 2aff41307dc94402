find_package(nlohmann_json 3 REQUIRED)
hri_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(cli_test hri)
hri_add_test(run_cli_test SOURCES run_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(run_cli_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(run_cli_test hri)
# Every program on the bad-input corpus (tests/data/bad-input/): exit 2 and a message naming
# what was wrong. Runs only argument and file checks (no simulation): a few seconds.
hri_add_test(bad_input_test SOURCES bad_input_test.cpp LIBS hri_planning)
target_compile_definitions(bad_input_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>"
                           HRI_TRAIN="$<TARGET_FILE:hri-train-predictor>"
                           HRI_BOUND="$<TARGET_FILE:hri-predictability-bound>")
add_dependencies(bad_input_test hri hri-train-predictor hri-predictability-bound)
foreach(program_and_macro hri-armsim:HRI_ARMSIM hri-executor:HRI_EXECUTOR
        hri-executor-loopback:HRI_LOOPBACK)
  string(REPLACE ":" ";" pm ${program_and_macro})
  list(GET pm 0 program)
  list(GET pm 1 macro)
  if(TARGET ${program})
    target_compile_definitions(bad_input_test PRIVATE ${macro}="$<TARGET_FILE:${program}>")
    add_dependencies(bad_input_test ${program})
  endif()
endforeach()
hri_add_test(behaviours_file_test SOURCES behaviours_file_test.cpp)
target_compile_definitions(behaviours_file_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(behaviours_file_test hri)
hri_add_test(text_table_test SOURCES text_table_test.cpp ${PROJECT_SOURCE_DIR}/host/app/text_table.cpp
             LIBS hri_host_includes)
# Camera to drives on a rendered recording (hri render-scene + hri run --camera tum:).
hri_add_test(camera_run_test SOURCES camera_run_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(camera_run_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(camera_run_test hri)
