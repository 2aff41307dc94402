# transport/: frames and plans on a CAN bus, shared by the executor's Linux port (firmware/ports)
# and the host (host/link): the CanBus interface, SocketCAN and the host end of the plan protocol
# (HostPlanLink). Include root: <hri/transport/...>. No heap (tests/: no allocator symbols in the
# library); the candump text logs are host/candump. Needs an OS: not built bare-metal.
add_library(hri_transport STATIC src/can_bus.cpp src/host_plan_link.cpp)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_sources(hri_transport PRIVATE src/socketcan_bus.cpp)
endif()
target_include_directories(hri_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hri_transport PUBLIC hri_protocol hri_common PRIVATE hri_warnings)
