#pragma once
// Robust depth for a detection: the median of the valid depths in its region (holes and depths
// outside [min_m, max_m] rejected), refined once to the depths within outlier_band_m of that
// median (drops background seen through the region). Too few valid depths: no depth.
// Also registration of a depth image into the colour camera when their intrinsics differ.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/camera_calibration.hpp"

namespace hri::perception {

struct DepthAssociationConfig {
  double min_m = 0.2;
  double max_m = 4.0;
  int min_valid_pixels = 5;
  double min_valid_fraction = 0.2;  // of the region's (masked) pixels
  double outlier_band_m = 0.05;
};

struct RobustDepth {
  double z_m = 0.0;
  int valid = 0;     // depths used
  int examined = 0;  // pixels in the (masked) region
};

// `depth` is CV_16UC1 with `depth_scale` metres per unit; `mask` (CV_8UC1, region.size()) may be
// empty. Returns nothing when the depth there is missing.
std::optional<RobustDepth> robustDepth(const cv::Mat& depth, double depth_scale,
                                       const cv::Rect& region, const cv::Mat& mask,
                                       const DepthAssociationConfig& config,
                                       std::vector<float>& scratch);

// Re-projects every depth pixel (depth camera intrinsics/distortion) into the colour camera
// (depth_to_colour, colour intrinsics/distortion), keeping the nearest surface per colour pixel;
// unfilled colour pixels are 0. `splat` > 1 writes a splat x splat block to close the small gaps
// left when the colour image is finer than the depth image. Output: CV_16UC1, colour size.
void registerDepthToColour(const cv::Mat& depth, const CameraIntrinsics& depth_intrinsics,
                           const Eigen::Matrix4d& depth_to_colour,
                           const CameraIntrinsics& colour_intrinsics, double depth_scale,
                           cv::Mat& registered, int splat = 2);

}  // namespace hri::perception
