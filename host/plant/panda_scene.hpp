#pragma once
// The Panda scene shared by the plant's arm ports (MujocoPlant, MujocoDrivenArm): the model file
// loaded with bodies spliced in at its human marker, the arm's joint / motor indices, the drives'
// tuning and their torque feed-forward (gravity + acceleration). Internal to host/plant: it
// names MuJoCo types, whose headers only host/plant's sources see.
#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include <hri/common/joint_types.hpp>

#include "plant/drive_velocity_loop.hpp"

namespace hri::plant::scene {

inline constexpr int kJoints = 7;

// Reads `model_path` (empty: the shipped model), puts `bodies_xml` where the file says
// <!-- hri:human -->, loads it with timestep dt_s. Null + error naming the problem.
mjModel* load(const std::string& model_path, const std::string& bodies_xml, double dt_s,
              std::string& scene_xml, std::string& error);

// Where the arm is in the model: panda_joint1..7, panda_motor1..7, the moving links.
struct ArmIndex {
  std::array<int, kJoints> qadr{}, dadr{}, act{};
  std::vector<int> robot_bodies;  // body ids of links 1-7 and the hand
};
bool indexArm(const mjModel* m, const std::string& what, ArmIndex& arm, std::string& error);

// Drive tuning from the arm's inertia at the current pose (as a drive's auto-tuning would):
// velocity bandwidth w, kp = M_jj w, PI zero at w/4. tuned_inertia = M_jj.
void tuneDrives(const mjModel* m, const mjData* d, const ArmIndex& arm, double bandwidth_rad_s,
                JointVector& tuned_inertia, std::array<DriveVelocityLoop, kJoints>& drives);

// Torque feed-forward of the drives after mj_step1: gravity -sum_b J_com,b^T m_b g (when
// `gravity`), plus the acceleration qdd through the tuned inertia (command) or M(q) (model).
// Scratch space preallocated (no heap per step).
struct FeedforwardScratch {
  std::vector<mjtNum> jac, accel, torque;
  void init(const mjModel* m);
};
JointVector feedforwardTorque(const mjModel* m, mjData* d, const ArmIndex& arm, bool gravity,
                              DriveFeedforward acceleration, const JointVector& tuned_inertia,
                              const JointVector& qdd, FeedforwardScratch& scratch);

}  // namespace hri::plant::scene
