# campaign/: many closed-loop runs, sharded and merged; exact binomial statistics; reports.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(hri_campaign STATIC binomial_interval.cpp campaign_runs.cpp campaign_report.cpp
                                shard_files.cpp)
target_link_libraries(hri_campaign PUBLIC hri_host_includes hri_sim nlohmann_json::nlohmann_json
                                   PRIVATE Threads::Threads hri_warnings)
