#pragma once
// DriveVelocityLoop: one joint drive's velocity servo, as a CiA 402 drive runs it in cyclic
// synchronous velocity mode: PI on the joint velocity error -> motor torque, plus a torque
// feed-forward (the arm's gravity, which the Panda's own controller compensates), saturated at
// the joint's torque limit. The integrator stops while the output is saturated (anti-windup).
// Runs at the physics rate; no heap, time passed in.
#include <string>

namespace hri::plant {

// Acceleration feed-forward of the velocity loop (PlantConfig::acceleration_feedforward).
enum class DriveFeedforward { kNone, kCommand, kModel };
const char* toString(DriveFeedforward f);
// "none" | "command" | "model"; false for anything else.
bool parseDriveFeedforward(const std::string& s, DriveFeedforward& out);

struct DriveGains {
  double kp = 0;            // N m per rad/s
  double ki = 0;            // N m per rad
  double torque_limit = 0;  // N m, > 0
};

class DriveVelocityLoop {
 public:
  void init(const DriveGains& gains);
  // Torque for this physics step of dt seconds; *saturated: the limit clipped it.
  double step(double qd_command, double qd_measured, double torque_feedforward, double dt,
              bool* saturated);
  void reset() { integral_ = 0; }
  const DriveGains& gains() const { return g_; }

 private:
  DriveGains g_{};
  double integral_ = 0;  // integral of the velocity error, rad
};

}  // namespace hri::plant
