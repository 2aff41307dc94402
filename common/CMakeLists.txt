# common/: the contract between host and firmware. No heap, no exceptions, no RTTI, fixed-size
# Eigen only; builds for every target down to Cortex-M.
add_library(hri_common INTERFACE)
target_include_directories(hri_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hri_common INTERFACE Eigen3::Eigen)
