# human/: the upper body as capsules (anthropometric sizes), the pose model (arm keypoints from a
# hand path and a fixed shoulder) and the geometry over time. Eigen only, no physics engine.
add_library(hri_human STATIC anthropometry.cpp arm_pose.cpp body_geometry.cpp human_motion.cpp
                             recorded_arm.cpp)
target_link_libraries(hri_human PUBLIC hri_host_includes hri_safety hri_hands Eigen3::Eigen
                                PRIVATE hri_warnings)
