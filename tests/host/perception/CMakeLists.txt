hri_add_test(hri_perception_test
  SOURCES camera_calibration_test.cpp tum_sequence_test.cpp depth_association_test.cpp
          deprojection_test.cpp hand_detectors_test.cpp dnn_heatmap_detector_test.cpp
          hand_localizer_test.cpp openni2_frame_source_test.cpp depth_noise_model_test.cpp
          tiny_onnx_model.cpp
  LIBS hri_perception)
hri_add_benchmark(hri_perception_bench SOURCES perception_bench.cpp LIBS hri_perception)

# The CLI end to end on a small rendered sequence: render, perceive against ground truth, and bad
# input exiting 2.
if(TARGET hri)
  set(_seq ${CMAKE_CURRENT_BINARY_DIR}/cli_glove_sequence)
  add_test(NAME hri_render_scene_cli
           COMMAND hri render-scene --out ${_seq} --frames 12 --width 320 --height 240 --hand glove)
  set_tests_properties(hri_render_scene_cli PROPERTIES LABELS unit FIXTURES_SETUP perception_seq)
  add_test(NAME hri_perceive_cli
           COMMAND hri perceive --tum ${_seq} --calib ${_seq}/calibration.yml --detector glove
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_hand.csv --max-median-mm 8 --max-p95-mm 20)
  set_tests_properties(hri_perceive_cli PROPERTIES LABELS unit FIXTURES_REQUIRED perception_seq)
  add_test(NAME hri_perceive_cli_bad_input
           COMMAND sh -c "$<TARGET_FILE:hri> perceive --tum ${_seq} --calib /nonexistent.yml; \
test $? -eq 2 && $<TARGET_FILE:hri> perceive --tum /nonexistent --calib ${_seq}/calibration.yml; \
test $? -eq 2 && $<TARGET_FILE:hri> perceive --tum ${_seq} --calib ${_seq}/calibration.yml \
--detector dnn --model /nonexistent.onnx; test $? -eq 2")
  set_tests_properties(hri_perceive_cli_bad_input PROPERTIES LABELS unit
                       FIXTURES_REQUIRED perception_seq)
endif()
