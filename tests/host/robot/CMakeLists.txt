hri_add_test(robot_kinematics_test SOURCES robot_kinematics_test.cpp
             LIBS hri_robot hri_allocation_counter)
hri_add_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS hri_robot)
hri_add_test(capsule_clearance_test SOURCES capsule_clearance_test.cpp
             LIBS hri_robot hri_allocation_counter)
hri_add_benchmark(robot_model_bench SOURCES robot_model_bench.cpp LIBS hri_robot)

# `hri robot`: the default model loads (exit 0); broken input gives exit 2 with the file and the
# element named.
if(TARGET hri)
  add_test(NAME hri_robot_cli.default_panda COMMAND hri robot --hand 0.45,0,0.45)
  set_tests_properties(hri_robot_cli.default_panda PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "7 joints.*20 vertices.*tool at q: position \\(0.3069, 0.0000, 0.4869\\).*clearance")
  set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  foreach(case "mesh|--urdf;${_data}/mesh_collision.urdf|link 'forearm' <collision> #1"
                "xml|--urdf;${_data}/broken_xml.urdf|XML error at line 4"
                "q_count|--q;1,2|--q has 2 values, the robot has 7 joints"
                "q_nan|--q;0,nan,0,0,0,0,0|--q: value nan is not in")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 arg1)
    list(GET parts 2 arg2)
    list(GET parts 3 expected)
    add_test(NAME hri_robot_cli.bad_${name}
             COMMAND sh -c "\"$0\" robot \"$1\" \"$2\" 2>&1; test $? -eq 2 && echo EXIT2"
                     $<TARGET_FILE:hri> ${arg1} ${arg2})
    set_tests_properties(hri_robot_cli.bad_${name} PROPERTIES LABELS unit
                         PASS_REGULAR_EXPRESSION "${expected}.*EXIT2")
  endforeach()
endif()
