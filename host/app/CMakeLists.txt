# The hri CLI: one <name>_command.cpp per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
add_executable(hri main.cpp can_budget_command.cpp qp_command.cpp)
target_link_libraries(hri PRIVATE hri_host_includes hri_qp hri_protocol CLI11::CLI11 hri_warnings)
