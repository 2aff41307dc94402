# candump/: candump -l log lines (format, parse, the writer) and LoggingBus, a CanBus that logs
# every frame it passes. Text and std::string, so not in common/ (heap-free for the firmware);
# used by `hri run --log` (host/link) and hil/'s loopback bus. Added from the top level for every
# hosted build, also the cross ones that build hil/.
add_library(hri_candump STATIC candump_log.cpp)
target_include_directories(hri_candump PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(hri_candump PUBLIC hri_transport hri_protocol PRIVATE hri_warnings)
