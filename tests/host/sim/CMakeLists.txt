hri_add_test(sim_test SOURCES closed_loop_test.cpp LIBS hri_sim)
