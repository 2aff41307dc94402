# sim/: the built-in closed loop (simulated hand, perception noise, predictor, planner, arm).
find_package(nlohmann_json 3 REQUIRED)
add_library(hri_sim STATIC closed_loop_sim.cpp sim_output.cpp true_arm.cpp)
target_link_libraries(hri_sim PUBLIC hri_arm hri_plant hri_pipeline hri_human hri_hands hri_planning hri_prediction hri_robot hri_perception
                              nlohmann_json::nlohmann_json
                              PRIVATE hri_plot hri_data_dir hri_warnings)
# campaign/: many runs of the closed loop (shards, merge, statistics, reports).
add_subdirectory(campaign)
