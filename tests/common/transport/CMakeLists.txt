# tests for common/transport
hri_add_test(hri_transport_test SOURCES socketcan_bus_test.cpp
             LIBS hri_transport hri_loopback_bus hri_allocation_counter)
