# The hri CLI: one <name>_command.cpp per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# hri run --bus loopback: the host loop against hil/'s in-process executor and drives.
add_library(hri_loopback_run STATIC loopback_run.cpp)
target_link_libraries(hri_loopback_run PUBLIC hri_link hri_loopback_harness PRIVATE hri_warnings)
add_executable(hri
  main.cpp
  qp_command.cpp
  behaviours_command.cpp
  behaviours_option.cpp
  sim_options.cpp
  text_table.cpp
  sim_command.cpp
  experiment1_command.cpp
  campaign_command.cpp
  campaign_execution.cpp
  campaign_figures.cpp
  sweep_command.cpp
  robot_command.cpp
  can_budget_command.cpp
  perceive_command.cpp
  render_scene_command.cpp
  predict_eval_command.cpp
  run_command.cpp
  study_command.cpp)
target_link_libraries(hri PRIVATE hri_host_includes hri_qp hri_sim hri_robot hri_protocol
                                  hri_perception hri_prediction hri_link hri_loopback_run hri_study
                                  hri_campaign hri_plot hri_cli
                                  nlohmann_json::nlohmann_json Threads::Threads hri_warnings)
# predict-eval and sim default to the shipped weights in <exe dir>/../share/hri-motion.
target_link_libraries(hri PRIVATE hri_data_dir)
