#pragma once
// Depth noise like an Intel RealSense L515 at 0.5-1.5 m: per-pixel Gaussian noise whose standard
// deviation grows linearly from 5 mm at 0.5 m to 14 mm at 1.5 m (extrapolated, clamped to
// [sigma_min_m, sigma_max_m]; a share correlated_variance_fraction of the variance is spatially
// correlated over about correlation_px pixels, so it does not average out over a hand region),
// random holes, holes at depth edges (mixed pixels are dropped by the
// camera) and on dark, low-reflectance surfaces, and no return outside the working range.
#include <cstdint>

#include <opencv2/core.hpp>

namespace hri::perception {

struct DepthNoiseModel {
  bool enabled = true;
  double near_m = 0.5;
  double sigma_near_m = 0.005;
  double far_m = 1.5;
  double sigma_far_m = 0.014;
  double sigma_min_m = 0.004;
  double sigma_max_m = 0.030;
  double correlated_variance_fraction = 0.1;
  int correlation_px = 16;
  double hole_probability = 0.02;      // any pixel
  double edge_hole_probability = 0.6;  // pixels next to a jump of more than edge_jump_m
  double edge_jump_m = 0.03;
  double dark_hole_probability = 0.10;  // pixels on dark (low IR reflectance) surfaces
  double min_range_m = 0.25;
  double max_range_m = 9.0;

  double sigmaAt(double z_m) const;
};

// The L515-like model above (the defaults).
DepthNoiseModel l515DepthNoise();
// No noise, no holes: depth is the rendered geometry (quantised to the depth unit).
DepthNoiseModel noiselessDepth();

// Applies the model to a true depth map (CV_32FC1 metres, 0 = no surface) and quantises to a
// CV_16UC1 image with `depth_scale` metres per unit. `dark` (CV_8UC1, may be empty) marks dark
// surfaces. Deterministic for a given seed.
void applyDepthNoise(const DepthNoiseModel& model, const cv::Mat& true_depth_m, const cv::Mat& dark,
                     double depth_scale, std::uint64_t seed, cv::Mat& depth_out);

}  // namespace hri::perception
