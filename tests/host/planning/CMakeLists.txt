add_library(hri_qp_generators STATIC ${PROJECT_SOURCE_DIR}/tests/support/qp_generators.cpp)
target_include_directories(hri_qp_generators PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hri_qp_generators PUBLIC hri_qp PRIVATE hri_warnings)

hri_add_test(qp_solver_test SOURCES qp/active_set_solver_test.cpp LIBS hri_qp hri_qp_generators)
hri_add_test(qp_allocation_test SOURCES qp/allocation_test.cpp
             LIBS hri_qp hri_qp_generators hri_allocation_counter)
hri_add_test(qp_file_test SOURCES qp/qp_file_test.cpp LIBS hri_qp hri_qp_generators)
hri_add_benchmark(qp_solver_bench SOURCES qp/active_set_solver_bench.cpp
                  LIBS hri_qp hri_qp_generators)

# Writes the example problems shipped in tests/data/qp (run by hand; see docs/qp.md).
add_executable(qp_write_examples qp/write_examples.cpp)
target_link_libraries(qp_write_examples PRIVATE hri_qp hri_qp_generators hri_warnings)

hri_add_test(planning_test SOURCES behaviour_test.cpp separating_plane_test.cpp motion_planner_test.cpp
             LIBS hri_planning hri_allocation_counter)
hri_add_benchmark(planner_cycle_bench SOURCES motion_planner_bench.cpp LIBS hri_planning)
