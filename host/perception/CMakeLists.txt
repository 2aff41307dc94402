# host/perception: RGB-D frames -> 3D hand position in the robot base frame (issue 6).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco dnn highgui)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENNI2 REQUIRED IMPORTED_TARGET libopenni2)

add_library(hri_perception STATIC
  aruco_hand_detector.cpp
  camera_calibration.cpp
  deprojection.cpp
  depth_association.cpp
  depth_noise_model.cpp
  dnn_heatmap_detector.cpp
  error_statistics.cpp
  glove_hand_detector.cpp
  hand_detector_factory.cpp
  hand_localizer.cpp
  hand_measurement.cpp
  hand_trajectory.cpp
  openni2_frame_source.cpp
  synthetic_perception.cpp
  synthetic_scene_renderer.cpp
  tum_sequence_reader.cpp
  tum_sequence_writer.cpp
)
target_link_libraries(hri_perception
  PUBLIC hri_host_includes Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE PkgConfig::OPENNI2 hri_warnings)
target_include_directories(hri_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
