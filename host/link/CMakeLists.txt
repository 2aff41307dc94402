# link/: the host end of the real loop (hri run): the planner over CAN to the executor.
find_package(nlohmann_json 3 REQUIRED)
add_library(hri_link STATIC
  absolute_ticker.cpp
  arm_feedback.cpp
  host_run.cpp
  host_session.cpp
  mpc_plan_source.cpp
  run_metrics.cpp)
target_link_libraries(hri_link PUBLIC hri_host_includes hri_pipeline hri_hands hri_planning hri_prediction
                               hri_robot hri_transport hri_candump
                               PRIVATE nlohmann_json::nlohmann_json hri_data_dir hri_warnings)
