# study/: Experiment 2 (the user study): plan, serve the questionnaires, simulate, export.
# The statistics are in study_analysis.py (statsmodels), called by `hri study analyse`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(hri_study STATIC study_design.cpp study_db.cpp study_plan.cpp study_measures.cpp
                             study_simulation.cpp child_process.cpp trial_runner.cpp
                             study_pages.cpp study_server.cpp)
target_link_libraries(hri_study PUBLIC hri_host_includes PkgConfig::SQLITE3
                                PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
                                        Threads::Threads hri_warnings)
