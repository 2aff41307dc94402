# plant/: the physical arm behind the executor: MuJoCo (Debian's libmujoco-dev, CMake package
# `mujoco`, linked by hand below) integrates the Panda model (model/panda.xml, shipped in the data dir), the firmware
# core's executor plays the plans, one PI velocity loop per drive produces the torques, and every
# robot-human contact is measured (docs/physics.md).
# Linked by hand: Debian 12's mujocoConfig.cmake names /usr/include/libqhull_r/ as an include
# directory, which exists only with libqhull-dev (not a dependency of libmujoco-dev), and CMake
# refuses an imported target with a missing include path. MuJoCo's own API needs only mujoco/.
find_path(HRI_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(HRI_MUJOCO_LIBRARY mujoco REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)
find_library(HRI_EGL_LIBRARY EGL REQUIRED)  # offscreen pictures (plant_video.cpp)
add_library(hri_plant STATIC drive_velocity_loop.cpp human_geometry.cpp mujoco_driven_arm.cpp
                             mujoco_plant.cpp panda_scene.cpp
                             plant_video.cpp yielding_human.cpp)
target_link_libraries(hri_plant PUBLIC hri_arm hri_hands hri_human hri_safety hri_executor_core hri_common Eigen3::Eigen
                                PRIVATE ${HRI_MUJOCO_LIBRARY} ${HRI_EGL_LIBRARY} opencv_core opencv_imgcodecs
                                        opencv_videoio hri_data_dir hri_warnings)
target_include_directories(hri_plant SYSTEM PRIVATE ${HRI_MUJOCO_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
