# planning/: separating planes + safety MPC (Algorithm 1), on top of our QP solver.
add_library(hri_qp STATIC
  qp/active_set_solver.cpp
  qp/kkt_residuals.cpp
  qp/qp_file.cpp)
target_link_libraries(hri_qp PUBLIC hri_host_includes Eigen3::Eigen PRIVATE hri_warnings)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(hri_qp PRIVATE nlohmann_json::nlohmann_json)
