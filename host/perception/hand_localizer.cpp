#include "perception/hand_localizer.hpp"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "perception/deprojection.hpp"

namespace hri::perception {

Status HandLocalizer::init(const CameraCalibration& calibration,
                           std::unique_ptr<HandDetector> detector,
                           const HandLocalizerConfig& config) {
  if (!detector) return Status::failure("HandLocalizer needs a detector");
  if (Status s = validateCalibration(calibration); !s.ok()) return s;
  calibration_ = calibration;
  detector_ = std::move(detector);
  config_ = config;
  return Status::success();
}

Status HandLocalizer::process(const RgbdFrame& frame, HandMeasurement& m) {
  m = missingHandMeasurement(frame.t);
  detection_ = HandDetection2D{};
  miss_.clear();
  if (!detector_) return Status::failure("HandLocalizer::process before init");
  const CameraIntrinsics& colour = calibration_.colour;
  if (frame.colour.type() != CV_8UC3 || frame.colour.cols != colour.width ||
      frame.colour.rows != colour.height) {
    return Status::failure("colour image is " + std::to_string(frame.colour.cols) + "x" +
                           std::to_string(frame.colour.rows) + " (type " +
                           std::to_string(frame.colour.type()) + "), calibration says " +
                           std::to_string(colour.width) + "x" + std::to_string(colour.height) +
                           " 8-bit BGR");
  }
  const CameraIntrinsics& depth_in = calibration_.depth ? *calibration_.depth : colour;
  if (frame.depth.type() != CV_16UC1 || frame.depth.cols != depth_in.width ||
      frame.depth.rows != depth_in.height) {
    return Status::failure("depth image is " + std::to_string(frame.depth.cols) + "x" +
                           std::to_string(frame.depth.rows) + ", calibration says " +
                           std::to_string(depth_in.width) + "x" + std::to_string(depth_in.height) +
                           " 16-bit");
  }
  if (!std::isfinite(frame.t)) return Status::failure("frame time stamp is not finite");
  if (!(frame.depth_scale > 0.0)) return Status::failure("frame depth scale must be positive");

  const cv::Mat* depth = &frame.depth;
  if (calibration_.depth) {
    registerDepthToColour(frame.depth, *calibration_.depth, calibration_.depth_to_colour, colour,
                          frame.depth_scale, registered_);
    depth = &registered_;
  }
  detection_ = detector_->detect(frame.colour, frame.t);
  if (!detection_.detected) {
    miss_ = "no hand in the colour image";
    return Status::success();
  }
  if (detection_.confidence < config_.min_confidence) {
    miss_ = "detection confidence below threshold";
    return Status::success();
  }
  const std::optional<RobustDepth> z = robustDepth(*depth, frame.depth_scale, detection_.region,
                                                   detection_.mask, config_.depth, scratch_);
  if (!z) {
    miss_ = "no valid depth on the hand";
    return Status::success();
  }
  const Eigen::Vector3d ray = pixelRay(colour, detection_.pixel);
  Eigen::Vector3d p_camera = z->z_m * ray;
  p_camera += detection_.surface_to_centre_m * ray.normalized();
  m.detected = true;
  m.position = transformPoint(calibration_.camera_to_base, p_camera);
  m.confidence = std::clamp(detection_.confidence, 0.0, 1.0);
  return Status::success();
}

cv::Mat drawHandMeasurement(const cv::Mat& bgr, const HandDetection2D& d,
                            const HandMeasurement& m) {
  cv::Mat out = bgr.clone();
  char text[128];
  if (m.detected) {
    cv::rectangle(out, d.region, cv::Scalar(0, 255, 255), 1);
    cv::drawMarker(out, cv::Point(cvRound(d.pixel.x), cvRound(d.pixel.y)), cv::Scalar(0, 0, 255),
                   cv::MARKER_CROSS, 12, 2);
    std::snprintf(text, sizeof(text), "t=%.3f hand (%.3f, %.3f, %.3f) m conf %.2f", m.t,
                  m.position.x(), m.position.y(), m.position.z(), m.confidence);
  } else {
    std::snprintf(text, sizeof(text), "t=%.3f no detection", m.t);
  }
  cv::putText(out, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3);
  cv::putText(out, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255),
              1);
  return out;
}

}  // namespace hri::perception
