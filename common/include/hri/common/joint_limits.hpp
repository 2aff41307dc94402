#pragma once
// Joint limits of the 7-DoF arm. Defaults: Franka Emika Panda, from Franka's published
// "Robot and interface specifications" (FCI documentation, limits for the joint space);
// see docs/firmware.md for the table and the source.
#include <hri/common/joint_types.hpp>

namespace hri {

struct JointLimits {
  JointVector q_min;    // rad
  JointVector q_max;    // rad
  JointVector qd_max;   // rad/s, symmetric
  JointVector qdd_max;  // rad/s^2, symmetric

  static JointLimits frankaPanda() {
    JointLimits l;
    l.q_max << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
    l.q_min << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
    l.qd_max << 2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100;
    l.qdd_max << 15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0;
    return l;
  }
};

}  // namespace hri
