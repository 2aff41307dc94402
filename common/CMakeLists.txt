# common/: the contract between host and firmware. No heap, no exceptions, no RTTI, fixed-size
# Eigen only; builds for every target down to Cortex-M.
add_library(hri_common INTERFACE)
target_include_directories(hri_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hri_common INTERFACE Eigen3::Eigen)

# Flags for code that must also run bare-metal: no exceptions, no RTTI.
add_library(hri_embedded_flags INTERFACE)
target_compile_options(hri_embedded_flags INTERFACE -fno-exceptions -fno-rtti)

# Plan codec, CRCs, CANopen / CiA 402 frames, bus budget.
add_library(hri_protocol STATIC
  src/bus_budget.cpp
  src/can_frame.cpp
  src/canopen.cpp
  src/crc.cpp
  src/executor_messages.cpp
  src/joint_plan.cpp
  src/plan_codec.cpp)
target_link_libraries(hri_protocol PUBLIC hri_common PRIVATE hri_warnings hri_embedded_flags)

# CAN transport (bus interface, SocketCAN, candump, plan link): needs an OS.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(transport)
endif()
