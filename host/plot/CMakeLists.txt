# plot/: figures through matplotlib (hri_plot.py); the C++ side only describes them as JSON.
find_package(nlohmann_json 3 REQUIRED)
add_library(hri_plot STATIC figure_writer.cpp)
target_link_libraries(hri_plot PUBLIC hri_host_includes nlohmann_json::nlohmann_json
                               PRIVATE hri_data_dir hri_warnings)

