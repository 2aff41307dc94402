#include "plant/mujoco_driven_arm.hpp"

#include <cmath>

#include "plant/panda_scene.hpp"

namespace hri::plant {

struct MujocoDrivenArm::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  scene::ArmIndex arm;
  scene::FeedforwardScratch ff;
  std::string scene_xml;

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

MujocoDrivenArm::MujocoDrivenArm() : m_(std::make_unique<Impl>()) {}
MujocoDrivenArm::~MujocoDrivenArm() = default;

bool MujocoDrivenArm::init(const DrivenArmConfig& config, std::string& error) {
  const double us = config.physics_dt_s * 1e6;
  if (!(config.physics_dt_s > 0 && config.physics_dt_s <= 0.001) ||
      std::fabs(us - std::round(us)) > 1e-6) {
    error = "physics timestep must be a whole number of microseconds in (0, 1 ms]";
    return false;
  }
  if (!(config.drive_bandwidth_rad_s > 0 && config.drive_bandwidth_rad_s <= 1000)) {
    error = "drive bandwidth must be in (0, 1000] rad/s";
    return false;
  }
  cfg_ = config;
  m_ = std::make_unique<Impl>();
  m_->m = scene::load(cfg_.model_path, "", cfg_.physics_dt_s, m_->scene_xml, error);
  if (m_->m == nullptr) return false;
  m_->d = mj_makeData(m_->m);
  if (!scene::indexArm(m_->m, cfg_.model_path.empty() ? "the shipped model" : cfg_.model_path,
                       m_->arm, error)) {
    return false;
  }
  m_->ff.init(m_->m);
  return true;
}

bool MujocoDrivenArm::reset(const JointVector& q, std::string& error) {
  mjModel* m = m_->m;
  mjData* d = m_->d;
  if (m == nullptr) {
    error = "MujocoDrivenArm::reset before a successful init";
    return false;
  }
  if (!q.allFinite()) {
    error = "start pose is not finite";
    return false;
  }
  mj_resetData(m, d);
  for (int j = 0; j < kNumJoints; ++j) d->qpos[m_->arm.qadr[j]] = q[j];
  mj_forward(m, d);
  scene::tuneDrives(m, d, m_->arm, cfg_.drive_bandwidth_rad_s, tuned_inertia_, drives_);
  tau_.setZero();
  brake_q_ = q;
  braked_.fill(true);  // power stages off until a drive is enabled
  steps_ = saturated_steps_ = 0;
  return true;
}

void MujocoDrivenArm::holdBrakes() {
  for (int j = 0; j < kNumJoints; ++j) {
    if (!braked_[j]) continue;
    m_->d->qpos[m_->arm.qadr[j]] = brake_q_[j];
    m_->d->qvel[m_->arm.dadr[j]] = 0;
  }
}

void MujocoDrivenArm::step(const JointVector& qd_target, const JointVector& qdd_target,
                           const std::array<bool, kNumJoints>& powered) {
  mjModel* m = m_->m;
  mjData* d = m_->d;
  for (int j = 0; j < kNumJoints; ++j) {
    if (!powered[j] && !braked_[j]) {  // the brake closes where the joint is
      brake_q_[j] = d->qpos[m_->arm.qadr[j]];
      drives_[j].reset();
    }
    braked_[j] = !powered[j];
  }
  holdBrakes();
  const JointVector qd = velocities();
  mj_step1(m, d);  // kinematics, mass matrix, bias forces at this instant
  JointVector qdd = qdd_target;
  for (int j = 0; j < kNumJoints; ++j) {
    if (braked_[j] || !std::isfinite(qdd[j])) qdd[j] = 0;
  }
  const JointVector tau_ff =
      scene::feedforwardTorque(m, d, m_->arm, cfg_.gravity_feedforward,
                               cfg_.acceleration_feedforward, tuned_inertia_, qdd, m_->ff);
  bool any_saturated = false;
  for (int j = 0; j < kNumJoints; ++j) {
    const int k = m_->arm.dadr[j];
    if (braked_[j]) {
      // The brake holds the joint's load (its gravity torque), so a locked joint does not jolt
      // the others through the mass matrix during the step; it is put back afterwards.
      tau_[j] = 0;
      d->qfrc_applied[k] = tau_ff[j];
    } else {
      bool sat = false;
      tau_[j] = drives_[j].step(qd_target[j], qd[j], tau_ff[j], cfg_.physics_dt_s, &sat);
      any_saturated |= sat;
      d->qfrc_applied[k] = 0;
    }
    d->ctrl[m_->arm.act[j]] = tau_[j];
  }
  saturated_steps_ += any_saturated;
  mj_step2(m, d);
  holdBrakes();
  ++steps_;
}

JointVector MujocoDrivenArm::positions() const {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = m_->d->qpos[m_->arm.qadr[j]];
  return q;
}

JointVector MujocoDrivenArm::velocities() const {
  JointVector v;
  for (int j = 0; j < kNumJoints; ++j) v[j] = m_->d->qvel[m_->arm.dadr[j]];
  return v;
}

}  // namespace hri::plant
