# planning/: separating planes + safety MPC (Algorithm 1), on top of our QP solver.
find_package(nlohmann_json 3 REQUIRED)
add_library(hri_qp STATIC
  qp/active_set_solver.cpp
  qp/kkt_residuals.cpp
  qp/qp_file.cpp)
target_link_libraries(hri_qp PUBLIC hri_host_includes Eigen3::Eigen
                             PRIVATE hri_warnings nlohmann_json::nlohmann_json)

# The behaviour presets are compiled in from host/config/behaviours.toml.
set(HRI_BEHAVIOURS_TOML ${PROJECT_SOURCE_DIR}/host/config/behaviours.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HRI_BEHAVIOURS_TOML})
file(READ ${HRI_BEHAVIOURS_TOML} HRI_BEHAVIOURS_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_behaviours.cpp CONTENT
  "namespace hri::planning {\nextern const char* const kBuiltinBehavioursToml;\nconst char* const kBuiltinBehavioursToml = R\"hri_toml(@HRI_BEHAVIOURS_TEXT@)hri_toml\";\n}\n"
  @ONLY)

find_package(tomlplusplus 3 REQUIRED)
add_library(hri_planning STATIC
  joint_trajectory.cpp
  behaviour.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_behaviours.cpp
  task_reference.cpp
  separating_plane_solver.cpp
  safety_mpc.cpp
  motion_planner.cpp)
target_link_libraries(hri_planning PUBLIC hri_qp hri_robot hri_protocol tomlplusplus::tomlplusplus
                                   PRIVATE hri_warnings)
