hri_add_test(human_model_test SOURCES human_model_test.cpp recorded_arm_test.cpp LIBS hri_human hri_hands)
