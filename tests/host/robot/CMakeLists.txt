hri_add_test(robot_kinematics_test SOURCES robot_kinematics_test.cpp
             LIBS hri_robot hri_allocation_counter)
hri_add_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS hri_robot)
hri_add_test(capsule_clearance_test SOURCES capsule_clearance_test.cpp
             LIBS hri_robot hri_allocation_counter)
