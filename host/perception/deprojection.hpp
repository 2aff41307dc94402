#pragma once
// Pixel + depth -> 3D: undistort the pixel to a normalised ray (x_n, y_n, 1), scale by the depth
// (z along the optical axis), then move to the robot base frame.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/camera_calibration.hpp"

namespace hri::perception {

// Normalised, undistorted image coordinates (x_n, y_n, 1) of a raw pixel.
Eigen::Vector3d pixelRay(const CameraIntrinsics& intrinsics, const cv::Point2d& pixel);

// Camera-frame point at depth z_m along the optical axis through `pixel`.
Eigen::Vector3d deprojectPixel(const CameraIntrinsics& intrinsics, const cv::Point2d& pixel,
                               double z_m);

// Raw (distorted) pixel of a camera-frame point; z must be positive.
cv::Point2d projectPoint(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& p_camera);

Eigen::Vector3d transformPoint(const Eigen::Matrix4d& transform, const Eigen::Vector3d& p);

}  // namespace hri::perception
