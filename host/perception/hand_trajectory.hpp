#pragma once
// A known 3D hand path for the synthetic renderer: samples in the robot base frame, with flags for
// the two kinds of dropout (hand not visible in the image, or no depth on the hand).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perception/status.hpp"

namespace hri::perception {

struct HandTrajectorySample {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // robot base frame [m]
  bool visible = true;         // false: the hand is not in the image (occluded / left the view)
  bool depth_dropout = false;  // true: the hand is seen but the depth camera returns nothing there
};

// CSV with a header line; columns t,x,y,z and optionally visible,depth_dropout (0/1). Times must
// increase; positions lie within kMaxTrajectoryRangeM of the base, |t| <= kMaxTrajectoryTimeS.
inline constexpr double kMaxTrajectoryRangeM = 100.0;
inline constexpr double kMaxTrajectoryTimeS = 1e6;
Status loadHandTrajectory(const std::string& file, std::vector<HandTrajectorySample>& samples);

struct DefaultTrajectoryOptions {
  int frames = 90;
  double rate_hz = 30.0;
  double near_m = 0.5;           // camera distance of the path's near end
  double far_m = 1.5;            // camera distance of the path's far end
  int dropout_every = 30;        // every N frames the hand disappears (0: never) ...
  int dropout_length = 2;        // ... for this many frames
  int depth_dropout_every = 45;  // every N frames the hand has no depth (0: never) ...
  int depth_dropout_length = 1;  // ... for this many frames
};

// A path that sweeps the camera distance from near_m to far_m and back (cosine profile) with
// lateral motion, expressed in the base frame via camera_to_base. A dropout covers the frames i
// with i % every >= every - length, so frame 0 always shows the hand.
std::vector<HandTrajectorySample> defaultHandTrajectory(const Eigen::Matrix4d& camera_to_base,
                                                        const DefaultTrajectoryOptions& options);

}  // namespace hri::perception
