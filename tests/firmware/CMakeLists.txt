# tests for firmware/
hri_add_test(hri_executor_core_test
  SOURCES core/joint_velocity_executor_test.cpp core/drive_manager_test.cpp
          core/executor_node_test.cpp
  LIBS hri_executor_core hri_allocation_counter)
