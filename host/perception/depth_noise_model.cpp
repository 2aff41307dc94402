#include "perception/depth_noise_model.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hri::perception {

double DepthNoiseModel::sigmaAt(double z_m) const {
  const double slope = (sigma_far_m - sigma_near_m) / (far_m - near_m);
  return std::clamp(sigma_near_m + slope * (z_m - near_m), sigma_min_m, sigma_max_m);
}

DepthNoiseModel l515DepthNoise() {
  return DepthNoiseModel{};
}

DepthNoiseModel noiselessDepth() {
  DepthNoiseModel m;
  m.enabled = false;
  return m;
}

void applyDepthNoise(const DepthNoiseModel& model, const cv::Mat& true_depth_m, const cv::Mat& dark,
                     double depth_scale, std::uint64_t seed, cv::Mat& depth_out) {
  CV_Assert(true_depth_m.type() == CV_32FC1);
  const int rows = true_depth_m.rows;
  const int cols = true_depth_m.cols;
  depth_out.create(rows, cols, CV_16UC1);
  cv::Mat gauss;
  cv::Mat uniform;
  if (model.enabled) {
    cv::RNG rng(seed == 0 ? 1 : seed);
    gauss.create(rows, cols, CV_32FC1);
    uniform.create(rows, cols, CV_32FC1);
    rng.fill(gauss, cv::RNG::NORMAL, 0.0, 1.0);
    rng.fill(uniform, cv::RNG::UNIFORM, 0.0, 1.0);
    const double f = std::clamp(model.correlated_variance_fraction, 0.0, 1.0);
    if (f > 0.0) {
      // Smooth unit-variance field: coarse white noise, bicubic upsampling, re-normalised.
      const int step = std::max(2, model.correlation_px);
      cv::Mat coarse(rows / step + 3, cols / step + 3, CV_32FC1);
      rng.fill(coarse, cv::RNG::NORMAL, 0.0, 1.0);
      cv::Mat smooth;
      cv::resize(coarse, smooth, cv::Size(coarse.cols * step, coarse.rows * step), 0, 0,
                 cv::INTER_CUBIC);
      smooth = smooth(cv::Rect(step, step, cols, rows));
      cv::Scalar mean, stddev;
      cv::meanStdDev(smooth, mean, stddev);
      const double scale = stddev[0] > 1e-9 ? 1.0 / stddev[0] : 0.0;
      cv::addWeighted(gauss, std::sqrt(1.0 - f), smooth, std::sqrt(f) * scale,
                      -std::sqrt(f) * scale * mean[0], gauss);
    }
  }
  const double max_units = 65535.0;
  for (int r = 0; r < rows; ++r) {
    const float* z = true_depth_m.ptr<float>(r);
    const float* up = true_depth_m.ptr<float>(std::max(r - 1, 0));
    const float* down = true_depth_m.ptr<float>(std::min(r + 1, rows - 1));
    const std::uint8_t* dk = dark.empty() ? nullptr : dark.ptr<std::uint8_t>(r);
    const float* g = model.enabled ? gauss.ptr<float>(r) : nullptr;
    const float* u = model.enabled ? uniform.ptr<float>(r) : nullptr;
    std::uint16_t* out = depth_out.ptr<std::uint16_t>(r);
    for (int c = 0; c < cols; ++c) {
      double d = z[c];
      if (!(d > 0.0)) {
        out[c] = 0;
        continue;
      }
      if (model.enabled) {
        if (d < model.min_range_m || d > model.max_range_m) {
          out[c] = 0;
          continue;
        }
        double hole_p = model.hole_probability;
        const float left = z[std::max(c - 1, 0)];
        const float right = z[std::min(c + 1, cols - 1)];
        const double jump = std::max(
            {std::abs(d - left), std::abs(d - right), std::abs(d - up[c]), std::abs(d - down[c])});
        if (jump > model.edge_jump_m) hole_p = std::max(hole_p, model.edge_hole_probability);
        if (dk != nullptr && dk[c] != 0) hole_p = std::max(hole_p, model.dark_hole_probability);
        if (u[c] < hole_p) {
          out[c] = 0;
          continue;
        }
        d += model.sigmaAt(d) * g[c];
      }
      const double units = std::round(d / depth_scale);
      out[c] = static_cast<std::uint16_t>(std::clamp(units, 0.0, max_units));
    }
  }
}

}  // namespace hri::perception
