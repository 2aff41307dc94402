#include "hil/armsim/simulated_arm.hpp"

namespace hri::armsim {

void SimulatedArm::init(const ArmModel& model, bus::CanBus& bus, std::uint64_t now_us,
                        JointDynamics* dynamics) {
  bus_ = &bus;
  dynamics_ = dynamics;
  last_us_ = now_us;
  pending_us_ = 0;
  joints_ = model.joints < 1 ? 1 : (model.joints > kNumJoints ? kNumJoints : model.joints);
  const JointLimits lim = JointLimits::frankaPanda();
  for (int j = 0; j < joints_; ++j) {
    DriveModel m = model.drive;
    if (dynamics != nullptr) m.standstill_velocity = dynamics->restVelocity();
    if (model.hard_stops_from_limits) {
      m.q_min = lim.q_min[j] - 0.05;
      m.q_max = lim.q_max[j] + 0.05;
    }
    drives_[j].init(static_cast<std::uint8_t>(model.first_node + j), m, model.q0[j]);
  }
}

void SimulatedArm::process(std::uint64_t now_us) {
  if (now_us > last_us_) {
    if (dynamics_ == nullptr) {
      const double dt = (now_us - last_us_) * 1e-6;
      for (int j = 0; j < joints_; ++j) drives_[j].advance(dt);
    } else {
      pending_us_ += now_us - last_us_;
      while (pending_us_ >= dynamics_->stepUs()) {
        pending_us_ -= dynamics_->stepUs();
        stepDynamics();
      }
    }
    last_us_ = now_us;
  }
  protocol::CanFrame f;
  while (bus_->receive(f, 0) == bus::BusStatus::kOk) {
    for (int j = 0; j < joints_; ++j) drives_[j].onFrame(f, out_);
  }
  for (int j = 0; j < joints_; ++j) drives_[j].tick(now_us, out_);
  while (out_.pop(f)) {
    if (bus_->send(f) != bus::BusStatus::kOk) ++send_errors_;
  }
}

void SimulatedArm::stepDynamics() {
  const double h = dynamics_->stepUs() * 1e-6;
  JointVector ref = JointVector::Zero(), accel = JointVector::Zero();
  std::array<bool, kNumJoints> powered{};  // joints without a drive stay braked
  for (int j = 0; j < joints_; ++j) powered[j] = drives_[j].servoTarget(h, ref[j], accel[j]);
  dynamics_->step(ref, accel, powered);
  const JointVector q = dynamics_->positions(), qd = dynamics_->velocities();
  for (int j = 0; j < joints_; ++j) drives_[j].setMeasured(q[j], qd[j]);
}

JointVector SimulatedArm::positions() const {
  JointVector q = JointVector::Zero();
  for (int j = 0; j < joints_; ++j) q[j] = drives_[j].position();
  return q;
}

JointVector SimulatedArm::velocities() const {
  JointVector v = JointVector::Zero();
  for (int j = 0; j < joints_; ++j) v[j] = drives_[j].velocity();
  return v;
}

}  // namespace hri::armsim
