#pragma once
// Camera intrinsics, distortion and the camera -> robot-base transform, read from / written to an
// OpenCV FileStorage file (YAML or XML). Keys:
//   camera_matrix (3x3), distortion_coefficients (1xN, N in {4,5,8,12,14}), image_width,
//   image_height: the colour camera (the frame detections are made in);
//   camera_to_base (4x4): colour optical frame (x right, y down, z forward) -> robot base;
//   depth_scale (optional, metres per depth unit, default 1/5000 as in TUM RGB-D);
//   depth_camera_matrix, depth_distortion_coefficients, depth_image_width, depth_image_height,
//   depth_to_colour (4x4) (optional): present when depth is NOT registered to colour.
#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/status.hpp"

namespace hri::perception {

struct CameraIntrinsics {
  cv::Matx33d camera_matrix = cv::Matx33d::eye();
  cv::Mat distortion = cv::Mat::zeros(1, 5, CV_64F);  // CV_64F, 1xN
  int width = 0;
  int height = 0;

  double fx() const { return camera_matrix(0, 0); }
  double fy() const { return camera_matrix(1, 1); }
  double cx() const { return camera_matrix(0, 2); }
  double cy() const { return camera_matrix(1, 2); }
  bool hasDistortion() const { return !distortion.empty() && cv::countNonZero(distortion) > 0; }
};

struct CameraCalibration {
  CameraIntrinsics colour;
  std::optional<CameraIntrinsics> depth;  // set when the depth image has its own intrinsics
  Eigen::Matrix4d depth_to_colour = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d camera_to_base = Eigen::Matrix4d::Identity();
  double depth_scale = 1.0 / 5000.0;
};

// A pinhole camera with no distortion.
CameraIntrinsics pinholeIntrinsics(int width, int height, double fx, double fy, double cx,
                                   double cy);

// Accepted ranges (docs/perception.md): focal lengths in pixels (a 64-pixel-wide image at 120°
// field of view has fx ≈ 18; a telephoto 16k image ≈ 1e5), zero skew, transforms rigid with a
// translation of at most kMaxTranslationM.
inline constexpr double kMinFocalLengthPx = 1.0;
inline constexpr double kMaxFocalLengthPx = 1e5;
inline constexpr double kMaxTranslationM = 100.0;

// Checks sizes, finiteness, focal lengths, zero skew and that transforms are rigid.
Status validateCalibration(const CameraCalibration& calibration);
Status validateRigidTransform(const Eigen::Matrix4d& transform, const std::string& name);

Status loadCalibration(const std::string& path, CameraCalibration& calibration);
Status saveCalibration(const std::string& path, const CameraCalibration& calibration);

}  // namespace hri::perception
