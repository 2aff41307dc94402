hri_add_test(hri_link_test SOURCES host_run_test.cpp LIBS hri_loopback_run)
