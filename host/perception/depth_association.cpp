#include "perception/depth_association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace hri::perception {

namespace {
double medianOf(std::vector<float>& v, std::size_t n) {
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.begin() + static_cast<std::ptrdiff_t>(n));
  double m = *mid;
  if (n % 2 == 0) {
    m = 0.5 * (m + *std::max_element(v.begin(), mid));
  }
  return m;
}
}  // namespace

std::optional<RobustDepth> robustDepth(const cv::Mat& depth, double depth_scale,
                                       const cv::Rect& region, const cv::Mat& mask,
                                       const DepthAssociationConfig& config,
                                       std::vector<float>& scratch) {
  if (depth.empty() || depth.type() != CV_16UC1) return std::nullopt;
  const cv::Rect r = region & cv::Rect(0, 0, depth.cols, depth.rows);
  if (r.area() <= 0) return std::nullopt;
  const bool masked = !mask.empty();
  if (masked && (mask.size() != region.size() || mask.type() != CV_8UC1)) return std::nullopt;
  scratch.resize(static_cast<std::size_t>(r.area()));
  std::size_t n = 0;
  int examined = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    const std::uint16_t* row = depth.ptr<std::uint16_t>(y);
    const std::uint8_t* m = masked ? mask.ptr<std::uint8_t>(y - region.y) : nullptr;
    for (int x = r.x; x < r.x + r.width; ++x) {
      if (m != nullptr && m[x - region.x] == 0) continue;
      ++examined;
      if (row[x] == 0) continue;
      const double z = row[x] * depth_scale;
      if (z < config.min_m || z > config.max_m) continue;
      scratch[n++] = static_cast<float>(z);
    }
  }
  const auto enough = [&](std::size_t count) {
    return static_cast<int>(count) >= config.min_valid_pixels &&
           static_cast<double>(count) >= config.min_valid_fraction * examined;
  };
  if (examined == 0 || !enough(n)) return std::nullopt;
  const double first = medianOf(scratch, n);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(scratch[i] - first) <= config.outlier_band_m) scratch[kept++] = scratch[i];
  }
  if (!enough(kept)) return std::nullopt;
  RobustDepth out;
  out.z_m = medianOf(scratch, kept);
  out.valid = static_cast<int>(kept);
  out.examined = examined;
  return out;
}

void registerDepthToColour(const cv::Mat& depth, const CameraIntrinsics& depth_intrinsics,
                           const Eigen::Matrix4d& depth_to_colour,
                           const CameraIntrinsics& colour_intrinsics, double depth_scale,
                           cv::Mat& registered, int splat) {
  CV_Assert(depth.type() == CV_16UC1);
  registered.create(colour_intrinsics.height, colour_intrinsics.width, CV_16UC1);
  registered.setTo(0);
  // Normalised rays of the depth pixels.
  std::vector<cv::Point2f> pixels;
  pixels.reserve(depth.total());
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u)
      pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
  }
  std::vector<cv::Point2f> rays;
  cv::undistortPoints(pixels, rays, cv::Mat(depth_intrinsics.camera_matrix),
                      depth_intrinsics.distortion);
  std::vector<cv::Point3f> points;
  points.reserve(pixels.size());
  std::vector<std::uint16_t> values;
  values.reserve(pixels.size());
  const Eigen::Matrix3d r = depth_to_colour.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = depth_to_colour.topRightCorner<3, 1>();
  for (int v = 0; v < depth.rows; ++v) {
    const std::uint16_t* row = depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (row[u] == 0) continue;
      const double z = row[u] * depth_scale;
      const cv::Point2f& n = rays[static_cast<std::size_t>(v * depth.cols + u)];
      const Eigen::Vector3d p = r * Eigen::Vector3d(n.x * z, n.y * z, z) + t;
      if (p.z() <= 1e-6) continue;
      points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
      const double units = std::round(p.z() / depth_scale);
      values.push_back(static_cast<std::uint16_t>(std::clamp(units, 1.0, 65535.0)));
    }
  }
  if (points.empty()) return;
  std::vector<cv::Point2f> projected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    cv::Mat(colour_intrinsics.camera_matrix), colour_intrinsics.distortion,
                    projected);
  // Pass 1: each point to its nearest colour pixel, nearest surface wins (z-buffer).
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const int u = static_cast<int>(std::lround(projected[i].x));
    const int v = static_cast<int>(std::lround(projected[i].y));
    if (u < 0 || v < 0 || u >= registered.cols || v >= registered.rows) continue;
    std::uint16_t& out = registered.at<std::uint16_t>(v, u);
    if (out == 0 || values[i] < out) out = values[i];
  }
  if (splat <= 1) return;
  // Pass 2: close the gaps (colour finer than depth) from the splat x splat block around each
  // point, only where pass 1 left nothing, so surfaces are not biased towards the nearest.
  cv::Mat filled = registered.clone();
  const int s = splat;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const int u0 = static_cast<int>(std::floor(projected[i].x + 0.5f - (s - 1) * 0.5f));
    const int v0 = static_cast<int>(std::floor(projected[i].y + 0.5f - (s - 1) * 0.5f));
    for (int dv = 0; dv < s; ++dv) {
      const int v = v0 + dv;
      if (v < 0 || v >= registered.rows) continue;
      const std::uint16_t* first = registered.ptr<std::uint16_t>(v);
      std::uint16_t* row = filled.ptr<std::uint16_t>(v);
      for (int du = 0; du < s; ++du) {
        const int u = u0 + du;
        if (u < 0 || u >= registered.cols || first[u] != 0) continue;
        if (row[u] == 0 || values[i] < row[u]) row[u] = values[i];
      }
    }
  }
  registered = filled;
}

}  // namespace hri::perception
