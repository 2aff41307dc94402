find_package(nlohmann_json 3 REQUIRED)
hri_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(cli_test hri)
