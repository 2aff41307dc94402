# tests for host/candump (candump_log_test replays frames through hil's loopback bus). Added from
# tests/ for every hosted build, the cross ones too (they build hil/), not from tests/host.
hri_add_test(candump_test SOURCES candump_log_test.cpp
             LIBS hri_candump hri_loopback_bus hri_allocation_counter)
