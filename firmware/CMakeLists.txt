# firmware/: the joint-velocity executor (portable core) and its ports.
# Core: no heap, no exceptions, no RTTI, no OS calls; time is passed in.
add_library(hri_executor_core STATIC
  core/drive_manager.cpp
  core/emcy_producer.cpp
  core/executor_node.cpp
  core/joint_velocity_executor.cpp
  core/plan_transfer_reporter.cpp)
# Include root: the project ("firmware/core/...", "firmware/ports/..."), so that an include says
# which module it is from.
target_include_directories(hri_executor_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_executor_core PUBLIC hri_protocol hri_common
                      PRIVATE hri_warnings hri_embedded_flags)

if(HRI_BUILD_LINUX_PORTS AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(ports/linux)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  add_subdirectory(ports/cortex_m)
endif()
