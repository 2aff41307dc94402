# study/: Experiment 2 tooling. Unit tests (design, database, measures, simulation), the web
# application over HTTP, and end-to-end checks in Python: a headless-Chromium session (label
# browser) and the statistics on synthetic studies (short versions here; the 200-study runs are
# documented commands in docs/study.md, label stats-long, off by default).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
hri_add_test(study_unit_test
  SOURCES study_design_test.cpp study_db_test.cpp study_measures_test.cpp
  LIBS hri_study nlohmann_json::nlohmann_json)
hri_add_test(study_server_test SOURCES study_server_test.cpp
  LIBS hri_study PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(study_server_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(study_server_test hri)

# Debian's interpreter (python3-statsmodels, python3-matplotlib are installed for it).
set(HRI_STUDY_PYTHON /usr/bin/python3)
set(study_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(effects ${PROJECT_SOURCE_DIR}/host/study/effects)
add_test(NAME study_browser_session
         COMMAND ${HRI_STUDY_PYTHON} ${study_dir}/browser_session_test.py --hri $<TARGET_FILE:hri>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/browser_session)
set_tests_properties(study_browser_session PROPERTIES LABELS "browser" TIMEOUT 300)
# The statistics do not exercise C++ beyond `hri study simulate`: release builds only.
if(NOT HRI_SANITIZE)
  add_test(NAME study_recovery_known_short
           COMMAND ${HRI_STUDY_PYTHON} ${study_dir}/analysis_recovery_test.py --hri $<TARGET_FILE:hri>
                   --check known --effects ${effects}/known.json --studies 40 --seed 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/recovery_known_short)
  add_test(NAME study_paper_pattern_short
           COMMAND ${HRI_STUDY_PYTHON} ${study_dir}/analysis_recovery_test.py --hri $<TARGET_FILE:hri>
                   --check paper --effects ${effects}/paper.json --studies 12 --seed 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/paper_pattern_short)
  set_tests_properties(study_recovery_known_short study_paper_pattern_short
                       PROPERTIES LABELS "unit;stats" TIMEOUT 600)
  # The 200-study checks (minutes): cmake -DHRI_STUDY_LONG_TESTS=ON, ctest -L stats-long.
  option(HRI_STUDY_LONG_TESTS "register the 200-study statistics checks" OFF)
endif()
if(HRI_STUDY_LONG_TESTS AND NOT HRI_SANITIZE)
  add_test(NAME study_recovery_known_200
           COMMAND ${HRI_STUDY_PYTHON} ${study_dir}/analysis_recovery_test.py --hri $<TARGET_FILE:hri>
                   --check known --effects ${effects}/known-one-measure.json --studies 200
                   --seed 1000
                   --out ${CMAKE_CURRENT_BINARY_DIR}/recovery_known_200)
  add_test(NAME study_paper_pattern_200
           COMMAND ${HRI_STUDY_PYTHON} ${study_dir}/analysis_recovery_test.py --hri $<TARGET_FILE:hri>
                   --check paper --effects ${effects}/paper.json --studies 200 --seed 2000
                   --out ${CMAKE_CURRENT_BINARY_DIR}/paper_pattern_200)
  set_tests_properties(study_recovery_known_200 study_paper_pattern_200
                       PROPERTIES LABELS "stats-long" TIMEOUT 7200)
endif()
hri_add_test(study_cli_test SOURCES study_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(study_cli_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(study_cli_test hri)
