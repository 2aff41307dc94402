# tests for common/transport (candump_log_test replays frames through hil's loopback bus)
hri_add_test(hri_transport_test SOURCES candump_log_test.cpp socketcan_bus_test.cpp
             LIBS hri_transport hri_loopback_bus hri_allocation_counter)
