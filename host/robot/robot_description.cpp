#include "robot/robot_description.hpp"

#include <cmath>

#include <Eigen/LU>

namespace hri::robot {
namespace {

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

bool finite(const Frame& f) {
  return f.rotation.allFinite() && f.translation.allFinite();
}

bool isRotation(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
         std::abs(r.determinant() - 1.0) < 1e-9;
}

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

std::string validateDescription(const RobotDescription& d) {
  const int n = d.jointCount();
  if (n < 1) return "robot has no moving joint";
  if (n > kMaxJoints) {
    return "robot has " + std::to_string(n) + " moving joints, at most " +
           std::to_string(kMaxJoints) + " are supported";
  }
  for (const JointDescription& j : d.joints) {
    const std::string where = "joint '" + j.name + "': ";
    if (!finite(j.origin) || !isRotation(j.origin.rotation)) return where + "invalid origin";
    if (!finite(j.axis) || std::abs(j.axis.norm() - 1.0) > 1e-9) return where + "axis not unit";
    const JointLimits& l = j.limits;
    if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper)) {
      return where + "position limits lower=" + std::to_string(l.lower) +
             " upper=" + std::to_string(l.upper) + " are not an interval";
    }
    if (!positiveFinite(l.velocity)) return where + "velocity limit must be finite and > 0";
    if (!positiveFinite(l.acceleration)) {
      return where + "acceleration limit must be finite and > 0";
    }
    if (!positiveFinite(l.jerk)) return where + "jerk limit must be finite and > 0";
  }
  if (!finite(d.tool) || !isRotation(d.tool.rotation)) return "invalid tool frame";
  if (static_cast<int>(d.capsules.size()) > kMaxCapsules) {
    return "robot has " + std::to_string(d.capsules.size()) + " collision shapes, at most " +
           std::to_string(kMaxCapsules) + " are supported";
  }
  for (std::size_t i = 0; i < d.capsules.size(); ++i) {
    const LinkCapsule& c = d.capsules[i];
    const std::string where = "collision shape " + std::to_string(i) + ": ";
    if (c.link < 0 || c.link > n) return where + "link index " + std::to_string(c.link);
    if (!finite(c.a) || !finite(c.b)) return where + "non-finite end point";
    if (!std::isfinite(c.radius) || c.radius < 0.0) return where + "radius must be >= 0";
  }
  if (countVertices(d) > kMaxVertices) {
    return "robot has " + std::to_string(countVertices(d)) + " collision vertices, at most " +
           std::to_string(kMaxVertices) + " are supported";
  }
  return {};
}

int countVertices(const RobotDescription& d) {
  int count = 0;
  for (const LinkCapsule& c : d.capsules) {
    if (c.link == 0) continue;
    count += (c.a == c.b) ? 1 : 2;
  }
  return count;
}

}  // namespace hri::robot
