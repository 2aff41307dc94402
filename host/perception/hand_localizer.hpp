#pragma once
// The perception pipeline for one frame: detect the hand in colour, associate robust depth
// (registered to colour first when the depth camera has its own intrinsics), deproject through
// the undistorted pinhole model and move to the robot base frame.
//   init(calibration, detector, config) once; process(frame) per frame (time comes in the frame).
#include <memory>
#include <string>
#include <vector>

#include "perception/camera_calibration.hpp"
#include "perception/depth_association.hpp"
#include "perception/hand_detector.hpp"
#include "perception/hand_measurement.hpp"
#include "perception/rgbd_frame.hpp"
#include "perception/status.hpp"

namespace hri::perception {

struct HandLocalizerConfig {
  DepthAssociationConfig depth;
  double min_confidence = 0.05;
};

class HandLocalizer {
 public:
  Status init(const CameraCalibration& calibration, std::unique_ptr<HandDetector> detector,
              const HandLocalizerConfig& config = {});
  // Fails (and measurement says "not detected") on frames that do not fit the calibration.
  // A frame where the hand or its depth is missing is a success with detected = false.
  Status process(const RgbdFrame& frame, HandMeasurement& measurement);

  const HandDetection2D& lastDetection() const { return detection_; }
  // Why the last frame gave no measurement ("" when it gave one).
  const std::string& lastMiss() const { return miss_; }
  HandDetector& detector() { return *detector_; }
  const CameraCalibration& calibration() const { return calibration_; }

 private:
  CameraCalibration calibration_;
  std::unique_ptr<HandDetector> detector_;
  HandLocalizerConfig config_;
  HandDetection2D detection_;
  cv::Mat registered_;
  std::vector<float> scratch_;
  std::string miss_;
};

// Draws the detection (region, centre, text with the base-frame position) on a copy of `bgr`.
cv::Mat drawHandMeasurement(const cv::Mat& bgr, const HandDetection2D& detection,
                            const HandMeasurement& measurement);

}  // namespace hri::perception
