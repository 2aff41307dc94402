#pragma once
// Hand = an ArUco marker on a wristband or glove (OpenCV 4.6 contrib aruco, old API). The hand
// pixel is the marker centre (intersection of the diagonals, exact under perspective); depth is
// read inside the marker square shrunk by region_shrink.
#include <opencv2/aruco.hpp>

#include "perception/hand_detector.hpp"

namespace hri::perception {

struct ArucoHandDetectorConfig {
  int dictionary = cv::aruco::DICT_4X4_50;
  int marker_id = -1;          // -1: any marker of the dictionary (the largest is taken)
  double region_shrink = 0.8;  // fraction of the marker square used for depth
  bool subpixel_corners = true;
  // Search first in a window around the last detection (fast path); full frame if not found.
  bool track_roi = true;
  double roi_scale = 3.0;  // window side = roi_scale * marker side in pixels (min 64 px)
};

class ArucoHandDetector : public HandDetector {
 public:
  explicit ArucoHandDetector(const ArucoHandDetectorConfig& config = {});
  HandDetection2D detect(const cv::Mat& bgr, double t) override;
  void reset() override { has_last_ = false; }
  std::string name() const override { return "aruco"; }

 private:
  bool detectIn(const cv::Mat& gray, const cv::Point2f& offset, HandDetection2D& out);

  ArucoHandDetectorConfig config_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
  cv::Mat gray_;
  bool has_last_ = false;
  cv::Rect2f last_box_;
};

}  // namespace hri::perception
