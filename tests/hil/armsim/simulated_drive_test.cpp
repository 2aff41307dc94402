#include "hil/armsim/simulated_drive.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace hri::armsim {
namespace {

using canopen::DriveState;

class DriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    drive.init(3, DriveModel{}, 0.25);
    drive.tick(0, out);
  }
  void cycle(std::uint16_t cw, double target, double dt = 0.001) {
    drive.onFrame(canopen::makeRpdo1(3, {cw, canopen::toFixed32(target, 1e-6)}), out);
    drive.onFrame(canopen::makeSync(), out);
    drive.advance(dt);
    t_us += static_cast<std::uint64_t>(dt * 1e6);
    drive.tick(t_us, out);
  }
  void enable() {
    drive.onFrame(canopen::makeNmt(canopen::NmtCommand::kStart, 0), out);
    cycle(canopen::kCwShutdown, 0);
    cycle(canopen::kCwSwitchOn, 0);
    cycle(canopen::kCwEnableOperation, 0);
    ASSERT_EQ(drive.state(), DriveState::kOperationEnabled);
  }
  SimulatedDrive drive;
  DriveTxQueue out;
  std::uint64_t t_us = 0;
};

TEST_F(DriveTest, BootsWithABootUpMessageAndAnswersSyncOnlyWhenOperational) {
  protocol::CanFrame f;
  ASSERT_TRUE(out.pop(f));
  std::uint8_t node;
  canopen::NmtState st;
  ASSERT_TRUE(canopen::parseHeartbeat(f, node, st));
  EXPECT_EQ(st, canopen::NmtState::kBootUp);
  out.clear();
  drive.onFrame(canopen::makeSync(), out);
  EXPECT_TRUE(out.empty());  // pre-operational: no PDOs
  drive.onFrame(canopen::makeNmt(canopen::NmtCommand::kStart, 3), out);
  drive.onFrame(canopen::makeSync(), out);
  ASSERT_EQ(out.size(), 2u);
  canopen::DriveTpdo1 t;
  ASSERT_TRUE(canopen::parseTpdo1(out[0], node, t));
  EXPECT_EQ(node, 3);
  EXPECT_EQ(canopen::decodeStatusword(t.statusword), DriveState::kSwitchOnDisabled);
  EXPECT_NEAR(t.position * 1e-6, 0.25, 1e-5);
}

TEST_F(DriveTest, VelocityServoTracksWithLagAndQuantisedFeedback) {
  enable();
  for (int i = 0; i < 300; ++i) cycle(canopen::kCwEnableOperation, 1.0);
  EXPECT_NEAR(drive.velocity(), 1.0, 1e-3);  // settled after 0.3 s
  // One step after a step change the drive has not yet reached the target (motor lag).
  out.clear();
  cycle(canopen::kCwEnableOperation, 0.0);
  EXPECT_GT(drive.velocity(), 0.5);
  out.clear();
  drive.onFrame(canopen::makeSync(), out);
  std::uint8_t node;
  std::int32_t v;
  ASSERT_TRUE(canopen::parseTpdo2(out[1], node, v));
  EXPECT_EQ(v % 100, 0);  // 1e-4 rad/s resolution
}

TEST_F(DriveTest, AccelerationIsSaturated) {
  enable();
  cycle(canopen::kCwEnableOperation, 3.0, 0.01);
  EXPECT_LE(drive.velocity(), DriveModel{}.max_accel * 0.01 + 1e-9);
}

TEST_F(DriveTest, QuickStopDeceleratesThenDisables) {
  enable();
  for (int i = 0; i < 300; ++i) cycle(canopen::kCwEnableOperation, 1.0);
  cycle(canopen::kCwQuickStop, 1.0);
  EXPECT_EQ(drive.state(), DriveState::kQuickStopActive);
  for (int i = 0; i < 200; ++i) cycle(canopen::kCwQuickStop, 0.0);
  EXPECT_EQ(drive.state(), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(drive.velocity(), 0.0);
}

TEST_F(DriveTest, InjectedFaultSendsEmcyAndNeedsAResetEdge) {
  enable();
  out.clear();
  drive.injectFault(0x2310);
  cycle(canopen::kCwEnableOperation, 0.0);
  bool emcy = false;
  protocol::CanFrame f;
  while (out.pop(f)) {
    std::uint8_t node;
    canopen::Emcy e;
    emcy |= canopen::parseEmcy(f, node, e) && e.error_code == 0x2310;
  }
  EXPECT_TRUE(emcy);
  for (int i = 0; i < 10; ++i) cycle(canopen::kCwEnableOperation, 0.0);
  EXPECT_EQ(drive.state(), DriveState::kFault);
  cycle(canopen::kCwFaultReset, 0.0);
  EXPECT_EQ(drive.state(), DriveState::kFault);  // cause still present
  drive.clearFaultCause();
  cycle(canopen::kCwDisableVoltage, 0.0);
  cycle(canopen::kCwFaultReset, 0.0);
  EXPECT_EQ(drive.state(), DriveState::kSwitchOnDisabled);
}

// CiA 301: after the fault is reset the drive says "error reset / no error" (EMCY 0x0000), once.
TEST_F(DriveTest, FaultResetSendsEmcyErrorReset) {
  enable();
  drive.injectFault(0x2310);
  for (int i = 0; i < 10; ++i) cycle(canopen::kCwEnableOperation, 0.0);
  ASSERT_EQ(drive.state(), DriveState::kFault);
  auto resets = [&] {
    int n = 0;
    protocol::CanFrame f;
    while (out.pop(f)) {
      std::uint8_t node;
      canopen::Emcy e;
      if (canopen::parseEmcy(f, node, e) && e.error_code == 0x0000) {
        EXPECT_EQ(node, 3);
        EXPECT_EQ(e.error_register, 0);
        ++n;
      }
    }
    return n;
  };
  EXPECT_EQ(resets(), 0);
  drive.clearFaultCause();
  cycle(canopen::kCwDisableVoltage, 0.0);
  EXPECT_EQ(resets(), 0);
  cycle(canopen::kCwFaultReset, 0.0);
  ASSERT_EQ(drive.state(), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(resets(), 1);
  for (int i = 0; i < 5; ++i) cycle(canopen::kCwShutdown, 0.0);
  EXPECT_EQ(resets(), 0);
}

TEST_F(DriveTest, ResetCommunicationBootsAgainWithABootUpMessage) {
  enable();
  out.clear();
  drive.onFrame(canopen::makeNmt(canopen::NmtCommand::kResetCommunication, 3), out);
  drive.tick(t_us, out);
  protocol::CanFrame f;
  ASSERT_TRUE(out.pop(f));
  std::uint8_t node;
  canopen::NmtState st;
  ASSERT_TRUE(canopen::parseHeartbeat(f, node, st));
  EXPECT_EQ(node, 3);
  EXPECT_EQ(st, canopen::NmtState::kBootUp);
  EXPECT_EQ(drive.nmt(), canopen::NmtState::kPreOperational);
}

// What a physics joint behind the drive is given (SimulatedArm with a JointDynamics): the target
// and its slope between SYNCs (the acceleration feed-forward), the ramp's slope while stopping.
TEST_F(DriveTest, ServoTargetIsTheSyncTargetWithItsSlopeThenTheQuickStopRamp) {
  enable();
  cycle(canopen::kCwEnableOperation, 0.0, 0.004);
  cycle(canopen::kCwEnableOperation, 0.4, 0.004);  // +0.4 rad/s in one 4 ms SYNC period
  double ref = 0, accel = 0;
  ASSERT_TRUE(drive.servoTarget(0.001, ref, accel));
  EXPECT_DOUBLE_EQ(ref, 0.4);
  EXPECT_NEAR(accel, 0.4 / 0.004, 1e-6);
  for (int i = 0; i < 300; ++i) cycle(canopen::kCwEnableOperation, 0.4);
  ASSERT_TRUE(drive.servoTarget(0.001, ref, accel));
  EXPECT_EQ(accel, 0.0);  // constant target
  cycle(canopen::kCwQuickStop, 0.4);
  ASSERT_EQ(drive.state(), DriveState::kQuickStopActive);
  const double before = ref;
  ASSERT_TRUE(drive.servoTarget(0.001, ref, accel));
  EXPECT_LT(ref, before);
  EXPECT_NEAR(accel, -DriveModel{}.quick_stop_decel, 1e-9);
  for (int i = 0; i < 100; ++i) cycle(canopen::kCwQuickStop, 0.0);
  ASSERT_EQ(drive.state(), DriveState::kSwitchOnDisabled);
  EXPECT_FALSE(drive.servoTarget(0.001, ref, accel));  // power stage off: brake
}

TEST_F(DriveTest, SilentDriveSendsNothingButStillObeys) {
  enable();
  drive.setSilent(true);
  out.clear();
  for (int i = 0; i < 200; ++i) cycle(canopen::kCwEnableOperation, 0.5);
  EXPECT_TRUE(out.empty());
  EXPECT_NEAR(drive.velocity(), 0.5, 1e-2);
}

}  // namespace
}  // namespace hri::armsim
