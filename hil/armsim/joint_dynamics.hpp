#pragma once
// JointDynamics: what moves the joints behind the simulated drives when it is not the drives'
// own servo model (DriveModel: PI + first-order lag, each joint on its own). SimulatedArm steps
// it at its fixed step with every drive's velocity target (after the drive's CiA 402 logic, e.g.
// the quick-stop ramp) and reports what it says back through the drives (encoder-quantised).
// hri-armsim --plant mujoco: MujocoJointDynamics (the Panda in MuJoCo, hil/armsim).
#include <array>
#include <cstdint>

#include <hri/common/joint_types.hpp>

namespace hri::armsim {

class JointDynamics {
 public:
  virtual ~JointDynamics() = default;
  // Fixed step, microseconds (> 0).
  virtual std::uint64_t stepUs() const = 0;
  // One step: velocity targets, their slope (acceleration feed-forward), and which drives' power
  // stages are on (off: the joint's holding brake keeps it where it is).
  virtual void step(const JointVector& qd_target, const JointVector& qdd_target,
                    const std::array<bool, kNumJoints>& powered) = 0;
  // Below this speed the joint counts as at rest: the drives' standstill threshold (CiA 402
  // velocity threshold 0x606F) that ends a quick stop and closes the brake.
  virtual double restVelocity() const = 0;
  virtual JointVector positions() const = 0;
  virtual JointVector velocities() const = 0;
};

}  // namespace hri::armsim
