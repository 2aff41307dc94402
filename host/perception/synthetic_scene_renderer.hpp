#pragma once
// Ray-cast RGB-D renderer of a table scene with a hand, for tests and demos. Robot base frame:
// z up, the table top is the plane z = 0 (x in [-0.4, 1.9], y in [-0.8, 0.8]), the floor is at
// z = -0.75 and a wall at x = -0.6. The hand is either
//   - a marker: a square ArUco marker (DICT_4X4_50, marker_id, black square of marker_side_m) on a
//     white plate centred on the hand position, facing the camera with a time-varying tilt; or
//   - a glove: a green sphere of glove_radius_m centred on the hand position.
// The camera is a pinhole with the calibration's distortion (rays come from undistorting each
// pixel centre). Depth can come from a second camera with its own intrinsics (calibration.depth,
// depth_to_colour) to exercise depth-to-colour registration.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/camera_calibration.hpp"
#include "perception/depth_noise_model.hpp"
#include "perception/hand_trajectory.hpp"
#include "perception/rgbd_frame.hpp"
#include "perception/status.hpp"

namespace hri::perception {

enum class HandAppearance { kMarker, kGlove };

// The default camera: 640x480 (or the given size), fx = fy = 600 * width / 640, no distortion,
// 1.7 m in front of the robot base at 0.75 m height, looking at (0.4, 0, 0.1).
CameraCalibration defaultSyntheticCalibration(int width = 640, int height = 480);

struct SyntheticSceneConfig {
  // Colour camera (+ optional separate depth camera) and its pose; default: see above.
  CameraCalibration calibration = defaultSyntheticCalibration();
  HandAppearance appearance = HandAppearance::kMarker;
  int marker_id = 7;
  double marker_side_m = 0.07;  // black square; the white plate is 8/6 of it
  double marker_max_tilt_rad = 0.35;
  double glove_radius_m = 0.045;
  DepthNoiseModel noise = l515DepthNoise();
  double colour_noise_sigma = 2.0;  // grey levels
  std::uint64_t seed = 1;
};

// Rigid transform of a camera at `eye` looking at `target` (optical frame: x right, y down,
// z forward), world up = +z.
Eigen::Matrix4d lookAtCameraToBase(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

class SyntheticSceneRenderer {
 public:
  Status init(const SyntheticSceneConfig& config);
  // Renders the frame at sample.t. frame_index seeds the noise (same index, same image).
  Status render(const HandTrajectorySample& sample, std::uint64_t frame_index, RgbdFrame& frame);
  const SyntheticSceneConfig& config() const { return config_; }

 private:
  struct Rays {
    int width = 0;
    int height = 0;
    std::vector<Eigen::Vector3d> direction;  // (x_n, y_n, 1) per pixel, camera frame
  };
  void castDepth(const Rays& rays, const Eigen::Matrix4d& camera_to_base,
                 const HandTrajectorySample& sample, cv::Mat& depth_m, cv::Mat& dark,
                 cv::Mat* colour, cv::Mat* hand_mask) const;

  SyntheticSceneConfig config_;
  Rays colour_rays_;
  Rays depth_rays_;
  cv::Mat marker_bits_;  // 6x6 CV_8UC1, 0 black / 255 white, border included
  bool initialised_ = false;
};

}  // namespace hri::perception
