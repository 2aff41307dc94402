# hands/: where the planning pipeline's hand measurements come from (HandSource, each frame
# stamped with the source's time), and the simulated hands that are the truth of a run.
add_library(hri_hands STATIC camera_source.cpp hand_input.cpp hand_scenario.cpp
                             replay_speed_gate.cpp ha_replay.cpp scenario_camera.cpp synthetic_camera.cpp
                             vr_replay.cpp)
target_link_libraries(hri_hands PUBLIC hri_host_includes hri_perception hri_robot
                                PRIVATE hri_data_dir hri_prediction hri_warnings)
