# One add_subdirectory per host module under test.
add_subdirectory(perception)
add_subdirectory(robot)
add_subdirectory(prediction)
add_subdirectory(planning)
add_subdirectory(sim)
add_subdirectory(campaign)
add_subdirectory(link)
add_subdirectory(app)
