# host/: camera -> hand position -> prediction -> planes -> MPC -> plan. Include root is host/.
# Libraries first (in data-flow order), the hri CLI last.
add_library(hri_host_includes INTERFACE)
target_include_directories(hri_host_includes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(perception)
add_subdirectory(robot)
add_subdirectory(prediction)
add_subdirectory(planning)
add_subdirectory(hands)
add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(link)
add_subdirectory(app)
