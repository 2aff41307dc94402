find_package(nlohmann_json 3 REQUIRED)
add_library(hri_qp_generators STATIC ${PROJECT_SOURCE_DIR}/tests/support/qp_generators.cpp)
target_include_directories(hri_qp_generators PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hri_qp_generators PUBLIC hri_qp PRIVATE hri_warnings)

hri_add_test(qp_solver_test SOURCES qp/active_set_solver_test.cpp LIBS hri_qp hri_qp_generators)
hri_add_test(qp_allocation_test SOURCES qp/allocation_test.cpp
             LIBS hri_qp hri_qp_generators hri_allocation_counter)
hri_add_test(qp_file_test SOURCES qp/qp_file_test.cpp LIBS hri_qp hri_qp_generators)
hri_add_test(qp_maros_test SOURCES qp/maros_meszaros_test.cpp LIBS hri_qp nlohmann_json::nlohmann_json)
# All 44 Maros-Meszaros problems of ../shared/data (present only on the development machines:
# skipped elsewhere), a few minutes: label maros, skipped by the release/debug/asan test presets.
# Run with: ctest --test-dir build/release -L maros
add_test(NAME qp_maros_full
         COMMAND bash -c "d=${PROJECT_SOURCE_DIR}/../shared/data/qp-maros-meszaros; \
[ -d \"$d\" ] || d=${PROJECT_SOURCE_DIR}/../../shared/data/qp-maros-meszaros; \
[ -d \"$d\" ] || exit 77; \
$<TARGET_FILE:hri> qp solve $(ls -d \"$d\"/*/) | tee /dev/stderr | \
grep -q 'reference: 44 ok, 0 wrong, 0 failed of 44'")
set_tests_properties(qp_maros_full PROPERTIES LABELS maros SKIP_RETURN_CODE 77 TIMEOUT 1800)
hri_add_benchmark(qp_solver_bench SOURCES qp/active_set_solver_bench.cpp
                  LIBS hri_qp hri_qp_generators)

# Writes the example problems shipped in tests/data/qp (run by hand; see docs/qp.md).
add_executable(qp_write_examples qp/write_examples.cpp)
target_link_libraries(qp_write_examples PRIVATE hri_qp hri_qp_generators hri_warnings)
# Dumps the bits of a fixed set of solves, to compare two builds of the solver (run by hand;
# compare_result_dumps.py, docs/benchmarks.md issue 16).
add_executable(qp_dump_results qp/dump_results.cpp)
target_link_libraries(qp_dump_results PRIVATE hri_qp hri_qp_generators hri_warnings)

hri_add_test(planning_test SOURCES behaviour_test.cpp separating_plane_test.cpp motion_planner_test.cpp
             LIBS hri_planning hri_allocation_counter)
hri_add_benchmark(planner_cycle_bench SOURCES motion_planner_bench.cpp LIBS hri_planning)
