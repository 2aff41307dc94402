#pragma once
// Hand = a coloured glove: HSV threshold, morphological opening, largest connected blob, and
// temporal gating (after a detection, only blobs within gate_radius_px + gate_growth_px_per_s * dt
// of the last position are accepted, dt being the time since that detection, for up to
// gate_timeout_s; then the gate opens again). The glove is modelled as a
// sphere of glove_radius_m: depth is read on the blob's inner disk (inner_disk_fraction of its
// radius), whose median depth lies radius * sqrt(1 - f^2 / 2) in front of the centre.
#include <opencv2/core.hpp>

#include "perception/hand_detector.hpp"

namespace hri::perception {

struct GloveHandDetectorConfig {
  cv::Scalar hsv_low = cv::Scalar(45, 90, 50);  // OpenCV HSV: H in [0, 180)
  cv::Scalar hsv_high = cv::Scalar(80, 255, 255);
  int min_area_px = 30;
  int opening_px = 3;  // kernel size of the opening (1 = none)
  double gate_radius_px = 60.0;
  double gate_growth_px_per_s = 600.0;  // about 1 m/s of hand speed at 1 m with f = 600 px
  double gate_timeout_s = 0.5;
  double glove_radius_m = 0.045;
  double inner_disk_fraction = 0.5;
  double full_confidence_area_px = 400.0;  // blobs this large get confidence 1
};

class GloveHandDetector : public HandDetector {
 public:
  explicit GloveHandDetector(const GloveHandDetectorConfig& config = {});
  HandDetection2D detect(const cv::Mat& bgr, double t) override;
  void reset() override { has_last_ = false; }
  std::string name() const override { return "glove"; }

 private:
  GloveHandDetectorConfig config_;
  cv::Mat hsv_;
  cv::Mat mask_;
  cv::Mat labels_;
  cv::Mat stats_;
  cv::Mat centroids_;
  cv::Mat kernel_;
  bool has_last_ = false;
  cv::Point2d last_pixel_;
  double last_t_ = 0.0;
};

}  // namespace hri::perception
