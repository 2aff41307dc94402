hri_add_test(hri_perception_test
  SOURCES camera_calibration_test.cpp tum_sequence_test.cpp depth_association_test.cpp
          deprojection_test.cpp hand_detectors_test.cpp dnn_heatmap_detector_test.cpp
          hand_localizer_test.cpp openni2_frame_source_test.cpp tiny_onnx_model.cpp
  LIBS hri_perception)
hri_add_benchmark(hri_perception_bench SOURCES perception_bench.cpp LIBS hri_perception)
