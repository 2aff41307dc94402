#pragma once
// One RGB-D frame as it leaves a frame source.
#include <opencv2/core.hpp>

namespace hri::perception {

// TUM RGB-D convention: 16-bit depth, 5000 units per metre (0.2 mm per unit).
inline constexpr double kTumDepthScale = 1.0 / 5000.0;

struct RgbdFrame {
  double t = 0.0;                       // time stamp [s]
  cv::Mat colour;                       // CV_8UC3, BGR
  cv::Mat depth;                        // CV_16UC1, 0 = no measurement (hole)
  double depth_scale = kTumDepthScale;  // metres per depth unit
};

}  // namespace hri::perception
