#pragma once
// How a yielding person's body part follows its scripted pose in the physics plant: the part is a
// free body with the ISO/TS 15066 effective mass of its region, driven towards its target pose by
// a critically damped spring-damper (the person's muscles) with the target's velocity fed
// forward. Force and torque are saturated: the person pushes into the robot with at most
// max_force_n, and a robot pressing harder moves the part away (docs/physics.md, "The person").
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hri::plant {

struct YieldingHumanConfig {
  // Tracking bandwidth: a free part lags its target by about a / w^2 at acceleration a
  // (2.8 mm at 10 m/s^2 for 60 rad/s).
  double natural_frequency_rad_s = 60;
  double max_force_n = 150;  // the largest push of one part (a modelling choice, docs/physics.md)
};

struct BodyWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, world frame, at the centre of mass
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, world frame
};

// The muscle wrench on a part of mass `mass_kg` (rotational inertia `inertia_kgm2` about its
// long axes) at x, v, q, w (world frame), towards x_target, v_target, q_target. The torque is
// saturated at max_force_n * lever_m (the part's half length plus radius). Gravity is not in it
// (the plant adds the part's weight).
BodyWrench trackingWrench(const YieldingHumanConfig& cfg, double mass_kg, double inertia_kgm2,
                          double lever_m, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                          const Eigen::Quaterniond& q, const Eigen::Vector3d& w,
                          const Eigen::Vector3d& x_target, const Eigen::Vector3d& v_target,
                          const Eigen::Quaterniond& q_target);

}  // namespace hri::plant
