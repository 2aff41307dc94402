hri_add_test(hands_test SOURCES hand_scenario_test.cpp scenario_camera_test.cpp camera_source_test.cpp
             vr_replay_test.cpp replay_speed_gate_test.cpp
             LIBS hri_hands)
