# Linux port: real-time loop, configuration, flag parser, hri-executor (SocketCAN, no heap) and
# hri-executor-loopback (the in-process harness, a test / demonstration program).
# The loop body on CAN interfaces, its own library so that the link-time heap check can read it.
add_library(hri_executor_bus_cycle STATIC bus_cycle.cpp)
target_include_directories(hri_executor_bus_cycle PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(hri_executor_bus_cycle PUBLIC hri_executor_core hri_can_bus
                      PRIVATE hri_warnings)
# Everything of hri-executor: no heap in any of it (checked on the linked executable).
add_library(hri_executor_linux STATIC command_line.cpp executor_app.cpp executor_config.cpp
                                executor_loop.cpp periodic_loop.cpp)
target_include_directories(hri_executor_linux PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(hri_executor_linux PUBLIC hri_executor_bus_cycle hri_executor_core hri_can_bus
                      PRIVATE hri_warnings)

add_executable(hri-executor main.cpp)
target_link_libraries(hri-executor PRIVATE hri_executor_linux hri_warnings)

# The loopback mode: ClosedLoop (LoopbackBus, scripted planner, simulated drives) allocates at
# start-up, so it is a program of its own.
add_library(hri_executor_loopback_app STATIC loopback_app.cpp)
target_link_libraries(hri_executor_loopback_app PUBLIC hri_executor_linux hri_loopback_harness
                      PRIVATE hri_warnings)
add_executable(hri-executor-loopback loopback_main.cpp)
target_link_libraries(hri-executor-loopback PRIVATE hri_executor_loopback_app hri_warnings)
