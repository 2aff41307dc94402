# One add_subdirectory per host module under test.
add_subdirectory(perception)
