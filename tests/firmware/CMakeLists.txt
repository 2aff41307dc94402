# tests for firmware/
hri_add_test(hri_executor_core_test
  SOURCES core/joint_velocity_executor_test.cpp core/drive_manager_test.cpp
          core/executor_node_test.cpp
  LIBS hri_executor_core hri_allocation_counter)

if(HRI_BUILD_LINUX_PORTS AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  hri_add_test(hri_executor_linux_test
    SOURCES ports/executor_config_test.cpp ports/executor_app_test.cpp ports/periodic_loop_test.cpp
            ports/bus_cycle_test.cpp
            ports/executor_loop_test.cpp ports/command_line_test.cpp
    LIBS hri_executor_linux hri_executor_loopback_app hri_allocation_counter)
endif()

hri_add_benchmark(hri_executor_bench SOURCES core/executor_bench.cpp LIBS hri_executor_core)
if(HRI_BUILD_LINUX_PORTS AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  hri_add_benchmark(hri_executor_loop_bench SOURCES ports/executor_loop_bench.cpp
                    LIBS hri_executor_linux hri_loopback_harness)
endif()
