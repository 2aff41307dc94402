#pragma once
// What perception hands to the planner: one measurement per camera frame, in the robot base frame.
#include <array>
#include <limits>

#include <Eigen/Core>

namespace hri::perception {

struct HandMeasurement {
  double t = 0.0;  // frame time stamp [s]
  bool detected = false;
  // Hand centre in the robot base frame [m]. When detected is false this is NaN on purpose:
  // a missing detection is never reported as a stale position.
  Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double confidence = 0.0;  // [0, 1]; 0 when not detected
};

// A missed frame: detected = false, position NaN, confidence 0.
HandMeasurement missingHandMeasurement(double t);

// Default half-size of the hand shape [m]: a box of +-0.10 m around the palm centre contains a
// human hand (about 0.19 m long, 0.09 m wide) whatever its orientation.
inline constexpr double kDefaultHandShapeRadiusM = 0.10;
inline constexpr int kHandShapeVertexCount = 8;
using HandShapeVertices = std::array<Eigen::Vector3d, kHandShapeVertexCount>;

// The 8 corners of the axis-aligned cube of half-size `radius` centred on `position`: their
// convex hull contains the sphere of that radius, so a plane separating the robot from these
// vertices separates it from the whole sphere (the vertices p_k^j of the separating-plane LP).
HandShapeVertices handShapeVertices(const Eigen::Vector3d& position,
                                    double radius = kDefaultHandShapeRadiusM);

}  // namespace hri::perception
