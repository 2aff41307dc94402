#pragma once
// One interface for every 2D hand detector: a colour image in, the hand's pixel and the image
// region whose depth belongs to it out.
#include <string>

#include <opencv2/core.hpp>

namespace hri::perception {

struct HandDetection2D {
  bool detected = false;
  cv::Point2d pixel;        // hand centre in the colour image (raw, distorted pixel coordinates)
  cv::Rect region;          // where its depth is read, clipped to the image
  cv::Mat mask;             // CV_8UC1 of region.size(); non-zero = hand pixel. Empty: whole region.
  double confidence = 0.0;  // [0, 1]
  // Distance from the seen surface to the hand centre along the viewing ray [m] (e.g. a glove
  // modelled as a sphere: the median depth of its inner disk is in front of the centre).
  double surface_to_centre_m = 0.0;
};

class HandDetector {
 public:
  virtual ~HandDetector() = default;
  // `bgr` is CV_8UC3; `t` the frame time [s] (for temporal gating).
  virtual HandDetection2D detect(const cv::Mat& bgr, double t) = 0;
  // Forget any temporal state (a new sequence starts).
  virtual void reset() {}
  virtual std::string name() const = 0;
};

}  // namespace hri::perception
