#pragma once
// Fixed-size joint vectors shared by host, firmware and hil. No heap: Eigen fixed-size only.
#include <Eigen/Core>

namespace hri {

inline constexpr int kNumJoints = 7;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

}  // namespace hri
