# Linux port: real-time loop, configuration, flag parser, hri-executor (SocketCAN, no heap). The
# in-process harness program hri-executor-loopback, which allocates, is in hil/loopback.
# The loop body on CAN interfaces, its own library so that the link-time heap check can read it.
add_library(hri_executor_bus_cycle STATIC bus_cycle.cpp)
target_include_directories(hri_executor_bus_cycle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_executor_bus_cycle PUBLIC hri_executor_core hri_transport
                      PRIVATE hri_warnings)
# Everything of hri-executor: no heap in any of it (checked on the linked executable).
add_library(hri_executor_linux STATIC command_line.cpp executor_app.cpp executor_config.cpp
                                executor_loop.cpp periodic_loop.cpp)
target_include_directories(hri_executor_linux PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_executor_linux PUBLIC hri_executor_bus_cycle hri_executor_core hri_transport
                      PRIVATE hri_warnings)

add_executable(hri-executor main.cpp)
target_link_libraries(hri-executor PRIVATE hri_executor_linux hri_warnings)
