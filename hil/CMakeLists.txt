# hil/: CAN bus interface (loopback + SocketCAN), simulated CiA 402 drives, loopback harness.
# Host-side code (heap allowed at set-up; the per-frame paths are preallocated).
add_library(hri_can_bus STATIC
  bus/can_bus.cpp
  bus/candump_log.cpp
  bus/loopback_bus.cpp)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_sources(hri_can_bus PRIVATE bus/socketcan_bus.cpp)
endif()
target_include_directories(hri_can_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hri_can_bus PUBLIC hri_protocol PRIVATE hri_warnings)

# Simulated CiA 402 drives.
add_library(hri_armsim STATIC
  armsim/simulated_arm.cpp
  armsim/simulated_drive.cpp)
target_include_directories(hri_armsim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hri_armsim PUBLIC hri_can_bus hri_protocol hri_common PRIVATE hri_warnings)

# In-process closed loop: scripted planner (a PlanSource) + host plan link + executor + drives.
add_library(hri_loopback_harness STATIC
  harness/closed_loop.cpp
  harness/host_plan_link.cpp
  harness/scripted_planner.cpp)
target_include_directories(hri_loopback_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hri_loopback_harness PUBLIC hri_armsim hri_can_bus hri_executor_core
                      PRIVATE hri_warnings)

# hri-armsim: the simulated drives on a SocketCAN interface.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  find_package(CLI11 REQUIRED)
  add_library(hri_armsim_app STATIC armsim/armsim_app.cpp)
  target_link_libraries(hri_armsim_app PUBLIC hri_armsim PRIVATE CLI11::CLI11 hri_warnings)
  add_executable(hri-armsim armsim/main.cpp)
  target_link_libraries(hri-armsim PRIVATE hri_armsim_app hri_warnings)
endif()
