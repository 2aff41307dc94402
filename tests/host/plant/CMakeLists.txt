hri_add_test(plant_test SOURCES drive_velocity_loop_test.cpp mujoco_plant_test.cpp
             plant_video_test.cpp LIBS hri_plant hri_sim hri_robot)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
# The scene test loads the written MJCF back with MuJoCo itself (found in host/plant).
target_include_directories(plant_test SYSTEM PRIVATE ${HRI_MUJOCO_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(plant_test PRIVATE ${HRI_MUJOCO_LIBRARY} opencv_core opencv_imgcodecs)
