# hil/: test equipment only: the loopback bus with fault injection, simulated CiA 402 drives, the
# in-process loopback harness, the vcan VM runner. The CAN transport itself is common/transport.
# Host-side code (heap allowed at set-up; the per-frame paths are preallocated). Include root:
# the project ("hil/bus/...", "hil/armsim/...", "hil/harness/...").
add_library(hri_loopback_bus STATIC bus/loopback_bus.cpp)
target_include_directories(hri_loopback_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_loopback_bus PUBLIC hri_transport hri_candump hri_protocol PRIVATE hri_warnings)

# Simulated CiA 402 drives.
add_library(hri_armsim STATIC
  armsim/simulated_arm.cpp
  armsim/simulated_drive.cpp)
target_include_directories(hri_armsim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_armsim PUBLIC hri_transport hri_protocol hri_common PRIVATE hri_warnings)

# The drives' joints moved by the MuJoCo Panda (hri-armsim --plant mujoco): needs host/plant, so
# only in trees that build the host and where MuJoCo is found (not the cross trees). host/ is
# added after hil/: the target hri_plant is linked by name and resolved at generation.
set(HRI_ARMSIM_MUJOCO OFF)
if(HRI_BUILD_HOST)
  find_path(HRI_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(HRI_MUJOCO_LIBRARY mujoco)
  if(HRI_MUJOCO_INCLUDE_DIR AND HRI_MUJOCO_LIBRARY)
    set(HRI_ARMSIM_MUJOCO ON)
    add_library(hri_armsim_mujoco STATIC armsim/mujoco_joint_dynamics.cpp)
    target_link_libraries(hri_armsim_mujoco PUBLIC hri_armsim hri_plant PRIVATE hri_warnings)
    target_compile_definitions(hri_armsim_mujoco PUBLIC HRI_ARMSIM_HAS_MUJOCO=1)
  endif()
endif()

# In-process closed loop: a PlanSource (the scripted planner here) + the host plan link
# (common/transport) + executor + simulated drives on loopback buses.
add_library(hri_loopback_harness STATIC
  harness/closed_loop.cpp
  harness/scripted_planner.cpp)
target_include_directories(hri_loopback_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_loopback_harness PUBLIC hri_armsim hri_loopback_bus hri_transport
                      hri_executor_core
                      PRIVATE hri_warnings)

# hri-executor-loopback: the executor's Linux port in real time against the in-process harness.
# ClosedLoop (LoopbackBus, scripted planner, simulated drives) allocates at start-up, so it is a
# program of hil/, not part of the heap-free hri-executor of firmware/.
if(TARGET hri_executor_linux)
  add_library(hri_executor_loopback_app STATIC loopback/loopback_app.cpp)
  target_link_libraries(hri_executor_loopback_app PUBLIC hri_executor_linux hri_loopback_harness
                        PRIVATE hri_warnings)
  add_executable(hri-executor-loopback loopback/main.cpp)
  target_link_libraries(hri-executor-loopback PRIVATE hri_executor_loopback_app hri_cli hri_warnings)
endif()

# hri-armsim: the simulated drives on a SocketCAN interface.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(hri_armsim_app STATIC armsim/armsim_app.cpp)
  target_link_libraries(hri_armsim_app PUBLIC hri_armsim PRIVATE hri_cli hri_warnings)
  if(HRI_ARMSIM_MUJOCO)
    target_link_libraries(hri_armsim_app PUBLIC hri_armsim_mujoco)
  endif()
  add_executable(hri-armsim armsim/main.cpp)
  target_link_libraries(hri-armsim PRIVATE hri_armsim_app hri_cli hri_warnings)
endif()

# vcan hardware-in-the-loop (docs/hil.md): the real programs on a real SocketCAN bus inside a qemu
# VM (this machine's kernel has no SocketCAN). Off by default so that the release / asan
# workflows stay fast; ./dev.sh hil turns it on. One VM boot runs all the scenarios (fixture);
# each scenario's ctest reads its PASS/FAIL line.
option(HRI_BUILD_HIL "Register the vcan HIL tests (qemu VM, ctest label hil)" OFF)
if(HRI_BUILD_HIL AND HRI_BUILD_HOST AND HRI_BUILD_TESTS AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(HRI_HIL_OUT ${CMAKE_BINARY_DIR}/hil-artifacts)
  set(HRI_HIL_RUN ${CMAKE_CURRENT_SOURCE_DIR}/vm/run_vm.sh $<TARGET_FILE_DIR:hri> ${HRI_HIL_OUT})
  add_custom_target(hil-vm COMMAND ${HRI_HIL_RUN} DEPENDS hri hri-executor hri-armsim
                    USES_TERMINAL COMMENT "vcan HIL scenarios in a qemu VM")
  add_test(NAME hil_vm_run
           COMMAND sh -c "\"$0\" \"$1\" \"$2\"; grep -q '^HIL-RESULT' \"$2/results.txt\""
                   ${HRI_HIL_RUN})
  set_tests_properties(hil_vm_run PROPERTIES LABELS hil FIXTURES_SETUP hil_vm TIMEOUT 600
                                             RUN_SERIAL ON)
  # camera: `hri run --camera tum:` on a recording rendered by run_vm.sh (docs/hil.md).
  foreach(s nominal host-killed drive-silent injection camera)
    add_test(NAME hil_${s} COMMAND grep "^HIL ${s} PASS" ${HRI_HIL_OUT}/results.txt)
    set_tests_properties(hil_${s} PROPERTIES LABELS hil FIXTURES_REQUIRED hil_vm)
  endforeach()
endif()
