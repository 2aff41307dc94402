# The hri CLI: one <name>_command.cpp per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
add_executable(hri main.cpp qp_command.cpp behaviours_command.cpp sim_options.cpp sim_command.cpp
                   experiment1_command.cpp can_budget_command.cpp)
target_link_libraries(hri PRIVATE hri_host_includes hri_qp hri_sim hri_protocol CLI11::CLI11 hri_warnings)
