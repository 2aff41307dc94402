#pragma once
// SimulatedDrive: one CiA 402 joint drive as the executor sees it on the bus. NMT slave with a
// heartbeat producer (boot-up message first), the drive side of the CiA 402 state machine,
// synchronous PDOs (RPDO1 applied and TPDO1/TPDO2 sent at SYNC, cyclic synchronous velocity),
// a PI velocity servo with first-order motor lag, encoder quantisation, acceleration / velocity
// saturation, hard stops, and fault injection (drive fault with EMCY, stop answering). The joint
// is moved by the drive's own servo (advance) or by a JointDynamics (servoTarget / setMeasured).
#include <cstdint>

#include <hri/protocol/canopen.hpp>
#include <hri/protocol/frame_queue.hpp>

namespace hri::armsim {

using DriveTxQueue = protocol::FrameQueue<64>;

struct DriveModel {
  double kp = 120.0;           // 1/s: acceleration per velocity error
  double ki = 3000.0;          // 1/s^2
  double motor_lag_s = 0.002;  // torque (acceleration) loop lag
  double max_accel = 40.0;     // rad/s^2 the motor delivers
  double max_velocity = 3.0;   // rad/s
  double q_min = -1e9;         // hard stops (a drive fault when reached)
  double q_max = 1e9;
  double encoder_lsb = 6.283185307179586 / (1 << 20);  // 20-bit encoder, rad
  double velocity_lsb = 1e-4;                  // rad/s, drive's velocity estimate resolution
  double quick_stop_decel = 20.0;              // 0x6085
  double standstill_velocity = 1e-3;           // rad/s: at rest, quick stop done (0x606F)
  std::uint32_t heartbeat_period_us = 100000;  // 0x1017
  double substep_s = 1e-4;                     // servo loop period of the simulation
};

class SimulatedDrive {
 public:
  void init(std::uint8_t node, const DriveModel& model, double q0);
  // Simulated time moves only through advance(); frames are handled at the current instant.
  void onFrame(const protocol::CanFrame& f, DriveTxQueue& out);
  void advance(double dt_s);
  // The joint moved by a JointDynamics instead of the drive's own servo (SimulatedArm does this):
  // servoTarget() is the CiA 402 side of one step of h seconds (quick-stop / fault ramp, state
  // changes): ref = the velocity the joint is to follow, ref_accel = its slope (between SYNCs in
  // Operation Enabled, the ramp's while stopping); false: power stage off, brake closed.
  // setMeasured() gives the joint's state after the step (what TPDOs report; hard stops).
  bool servoTarget(double h, double& ref, double& ref_accel);
  void setMeasured(double q, double qd);
  void tick(std::uint64_t now_us, DriveTxQueue& out);  // heartbeat producer

  void injectFault(std::uint16_t emcy_code = 0x5530);  // default: "drive hardware" class
  void clearFaultCause() { fault_cause_ = false; }
  void setSilent(bool silent) { silent_ = silent; }

  std::uint8_t node() const { return node_; }
  canopen::DriveState state() const { return state_; }
  canopen::NmtState nmt() const { return nmt_; }
  double position() const { return q_; }
  double velocity() const { return qd_; }
  double targetVelocity() const { return target_; }
  std::uint32_t syncs() const { return syncs_; }

 private:
  void send(const protocol::CanFrame& f, DriveTxQueue& out);
  void enterFault(std::uint16_t code, DriveTxQueue* out);
  void checkHardStops();

  std::uint8_t node_ = 1;
  DriveModel m_{};
  canopen::NmtState nmt_ = canopen::NmtState::kBootUp;
  canopen::DriveState state_ = canopen::DriveState::kNotReadyToSwitchOn;
  bool boot_sent_ = false;
  bool silent_ = false;
  bool fault_cause_ = false;
  std::uint16_t pending_emcy_ = 0;
  std::uint16_t rx_controlword_ = 0;
  std::int32_t rx_target_ = 0;
  bool rx_pending_ = false;
  std::uint16_t last_controlword_ = 0;
  double target_ = 0;
  double q_ = 0, qd_ = 0, accel_ = 0, integral_ = 0, ramp_ref_ = 0;
  double since_sync_s_ = 0;  // time since the last SYNC
  double sync_slope_ = 0;    // target change / time between the last two SYNCs, rad/s^2
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint32_t syncs_ = 0;
};

}  // namespace hri::armsim
