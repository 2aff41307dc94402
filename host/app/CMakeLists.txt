# The hri CLI: one <name>_command.cpp per subcommand, registered in main.cpp.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(hri main.cpp qp_command.cpp predict_eval_command.cpp)
target_link_libraries(hri PRIVATE hri_host_includes hri_qp hri_prediction CLI11::CLI11
                                  nlohmann_json::nlohmann_json hri_warnings)
# predict-eval defaults to the weights shipped in the source tree.
target_compile_definitions(hri PRIVATE HRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
