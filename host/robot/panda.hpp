#pragma once
// The default arm: Franka Emika Panda (7 DoF) with the Franka Hand. Its published numbers (modified
// DH, Craig convention; joint limits) live here for tests and docs; the model the planner uses is
// loaded from the shipped URDF (host/robot/urdf/panda.urdf, embedded in the library) exactly like
// any other arm. Sources of every number: docs/robot.md.
#include <array>
#include <string>

#include "robot/robot_description.hpp"
#include "robot/robot_types.hpp"

namespace hri::robot::panda {

// One modified-DH row: T_{i-1,i} = RotX(alpha) * TransX(a) * RotZ(theta + q) * TransZ(d).
struct DhRow {
  double a;      // m
  double d;      // m
  double alpha;  // rad
  double theta;  // rad, offset added to q (0 for every Panda joint)
};

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr std::array<DhRow, 7> kDh = {{
    {0.0, 0.333, 0.0, 0.0},
    {0.0, 0.0, -kPi / 2, 0.0},
    {0.0, 0.316, kPi / 2, 0.0},
    {0.0825, 0.0, kPi / 2, 0.0},
    {-0.0825, 0.384, -kPi / 2, 0.0},
    {0.0, 0.0, kPi / 2, 0.0},
    {0.088, 0.0, kPi / 2, 0.0},
}};
inline constexpr double kFlangeD = 0.107;     // m, link 7 -> flange along z7
inline constexpr double kHandYaw = -kPi / 4;  // rad, flange -> hand about z
inline constexpr double kHandTcpD = 0.1034;   // m, hand -> TCP (between the fingertips)

inline constexpr std::array<double, 7> kPositionLower = {-2.8973, -1.7628, -2.8973, -3.0718,
                                                         -2.8973, -0.0175, -2.8973};
inline constexpr std::array<double, 7> kPositionUpper = {2.8973, 1.7628, 2.8973, -0.0698,
                                                         2.8973, 3.7525, 2.8973};
inline constexpr std::array<double, 7> kVelocity = {2.1750, 2.1750, 2.1750, 2.1750,
                                                    2.6100, 2.6100, 2.6100};
inline constexpr std::array<double, 7> kAcceleration = {15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0};
inline constexpr std::array<double, 7> kJerk = {7500.0, 3750.0,  5000.0, 6250.0,
                                                7500.0, 10000.0, 10000.0};
inline constexpr std::array<double, 7> kEffort = {87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0};

// libfranka's / franka_ros' "ready" pose: q = (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4).
inline JointVector readyPose() {
  JointVector q;
  q << 0.0, -kPi / 4, 0.0, -3 * kPi / 4, 0.0, kPi / 2, kPi / 4;
  return q;
}

// The shipped URDF text (embedded at build time; the file itself is installed as
// share/hri-motion/urdf/panda.urdf).
const std::string& urdfText();

// Loads the embedded URDF (base panda_link0, tip panda_hand_tcp). False + message on failure.
bool loadDescription(RobotDescription& out, std::string* error = nullptr);

}  // namespace hri::robot::panda
