# Linux port: real-time loop, configuration, hri-executor (SocketCAN or in-process loopback).
find_package(CLI11 REQUIRED)
add_library(hri_executor_linux STATIC executor_app.cpp executor_config.cpp executor_loop.cpp periodic_loop.cpp)
target_include_directories(hri_executor_linux PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(hri_executor_linux PUBLIC hri_executor_core hri_can_bus hri_loopback_harness
                      PRIVATE CLI11::CLI11 hri_warnings)

add_executable(hri-executor main.cpp)
target_link_libraries(hri-executor PRIVATE hri_executor_linux hri_warnings)
