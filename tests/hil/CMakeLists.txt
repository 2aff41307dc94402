# tests for hil/
hri_add_test(hri_loopback_bus_test SOURCES bus/loopback_bus_test.cpp
             LIBS hri_loopback_bus hri_allocation_counter)
hri_add_test(hri_armsim_test SOURCES armsim/simulated_drive_test.cpp LIBS hri_armsim)
hri_add_test(hri_closed_loop_test
  SOURCES harness/closed_loop_test.cpp
  LIBS hri_loopback_harness hri_allocation_counter)
# hri-armsim --plant mujoco (only where MuJoCo is found: hil/CMakeLists.txt).
if(TARGET hri_armsim_mujoco)
  hri_add_test(hri_armsim_mujoco_test SOURCES armsim/mujoco_drives_test.cpp
               LIBS hri_armsim_mujoco hri_loopback_harness hri_allocation_counter)
endif()
if(TARGET hri_armsim_mujoco)
  hri_add_benchmark(hri_closed_loop_plant_bench SOURCES harness/closed_loop_plant_bench.cpp
                    LIBS hri_armsim_mujoco hri_loopback_harness hri_allocation_counter)
endif()
