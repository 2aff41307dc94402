# The hri CLI: one <name>_command.cpp per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
add_executable(hri main.cpp qp_command.cpp perceive_command.cpp render_scene_command.cpp)
target_link_libraries(hri PRIVATE hri_host_includes hri_qp hri_perception CLI11::CLI11 hri_warnings)
