#include "firmware/core/drive_manager.hpp"

#include <gtest/gtest.h>

namespace hri::firmware {
namespace {

using canopen::DriveState;

constexpr std::uint64_t kT0 = 1000000;

void feedAll(DriveManager& dm, DriveState s, std::uint64_t t, bool heartbeat = true) {
  for (int j = 0; j < kNumJoints; ++j) {
    const auto node = static_cast<std::uint8_t>(1 + j);
    dm.onFrame(canopen::makeTpdo1(node, {canopen::encodeStatusword(s), 1000 * (j + 1)}), t);
    dm.onFrame(canopen::makeTpdo2(node, -500 * (j + 1)), t);
    if (heartbeat) dm.onFrame(canopen::makeHeartbeat(node, canopen::NmtState::kOperational), t);
  }
}

TEST(DriveManager, StartsTheDrivesWalksTheStateMachineAndSendsPdosThenSync) {
  DriveManager dm;
  dm.init(DriveManagerConfig{}, kT0);
  ArmTxQueue tx;
  dm.process(kT0, JointVector::Constant(0.5), false, tx);
  ASSERT_EQ(tx.size(), 1u + 7u + 1u);  // NMT start all, 7 RPDO1, SYNC
  canopen::NmtCommand cmd;
  std::uint8_t node;
  ASSERT_TRUE(canopen::parseNmt(tx[0], cmd, node));
  EXPECT_EQ(cmd, canopen::NmtCommand::kStart);
  EXPECT_EQ(node, 0);
  EXPECT_TRUE(canopen::isSync(tx[8]));
  canopen::DrivePdoCommand c;
  ASSERT_TRUE(canopen::parseRpdo1(tx[1], node, c));
  EXPECT_EQ(c.controlword, canopen::kCwDisableVoltage);  // state still unknown
  EXPECT_EQ(c.target_velocity, 0);                       // not enabled: no motion

  const DriveState walk[] = {DriveState::kSwitchOnDisabled, DriveState::kReadyToSwitchOn,
                             DriveState::kSwitchedOn, DriveState::kOperationEnabled};
  const std::uint16_t expect_cw[] = {canopen::kCwShutdown, canopen::kCwSwitchOn,
                                     canopen::kCwEnableOperation, canopen::kCwEnableOperation};
  std::uint64_t t = kT0;
  for (int i = 0; i < 4; ++i) {
    t += 4000;
    feedAll(dm, walk[i], t);
    tx.clear();
    dm.process(t, JointVector::Constant(0.5), false, tx);
    ASSERT_EQ(tx.size(), 8u);  // everyone operational: no more NMT
    ASSERT_TRUE(canopen::parseRpdo1(tx[0], node, c));
    EXPECT_EQ(c.controlword, expect_cw[i]) << i;
  }
  EXPECT_TRUE(dm.allEnabled());
  EXPECT_EQ(c.target_velocity, 500000);
  EXPECT_NEAR(dm.positions()[2], 3000e-6, 1e-12);
  EXPECT_NEAR(dm.velocities()[2], -1500e-6, 1e-12);
  tx.clear();
  dm.process(t, JointVector::Constant(0.5), true, tx);  // quick stop
  ASSERT_TRUE(canopen::parseRpdo1(tx[3], node, c));
  EXPECT_EQ(c.controlword, canopen::kCwQuickStop);
  EXPECT_EQ(c.target_velocity, 0);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kNone);
}

TEST(DriveManager, ReportsADriveFaultOnceAndResetsItOnlyOnRequest) {
  DriveManager dm;
  dm.init(DriveManagerConfig{}, kT0);
  feedAll(dm, DriveState::kOperationEnabled, kT0);
  dm.onFrame(canopen::makeTpdo1(4, {canopen::encodeStatusword(DriveState::kFault), 0}), kT0 + 1);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kDriveFault);
  dm.onFrame(canopen::makeTpdo1(4, {canopen::encodeStatusword(DriveState::kFault), 0}), kT0 + 2);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kNone);  // same fault, not a new event
  EXPECT_EQ(dm.faultCount(), 1u);
  ArmTxQueue tx;
  dm.process(kT0 + 3, JointVector::Zero(), true, tx);
  std::uint8_t node;
  canopen::DrivePdoCommand c;
  ASSERT_TRUE(canopen::parseRpdo1(tx[3], node, c));
  EXPECT_EQ(node, 4);
  EXPECT_EQ(c.controlword, canopen::kCwDisableVoltage);  // no reset without a request
  dm.requestFaultReset();
  tx.clear();
  dm.process(kT0 + 4, JointVector::Zero(), true, tx);
  ASSERT_TRUE(canopen::parseRpdo1(tx[3], node, c));
  EXPECT_EQ(c.controlword, canopen::kCwFaultReset);
}

TEST(DriveManager, EmcyFromADriveIsAFault) {
  DriveManager dm;
  dm.init(DriveManagerConfig{}, kT0);
  canopen::Emcy e;
  e.error_code = 0x2310;
  dm.onFrame(canopen::makeEmcy(6, e), kT0);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kDriveFault);
  EXPECT_EQ(dm.drive(5).last_emcy, 0x2310);
}

TEST(DriveManager, HeartbeatConsumerDetectsASilentDrive) {
  DriveManagerConfig cfg;
  DriveManager dm;
  dm.init(cfg, kT0);
  ArmTxQueue tx;
  std::uint64_t t = kT0;
  for (; t < kT0 + 1000000; t += 4000) {
    for (int j = 0; j < kNumJoints; ++j) {
      if (j == 2 && t > kT0 + 400000) continue;  // drive 3 goes silent
      if ((t - kT0) % 100000 == 0) {
        dm.onFrame(canopen::makeHeartbeat(static_cast<std::uint8_t>(1 + j),
                                          canopen::NmtState::kOperational),
                   t);
      }
    }
    tx.clear();
    dm.process(t, JointVector::Zero(), false, tx);
    const DriveEvent e = dm.takeEvent();
    if (e == DriveEvent::kHeartbeatLoss) break;
    ASSERT_EQ(e, DriveEvent::kNone);
  }
  // Last heartbeat at 0.4 s, consumer time 0.3 s: detected in the first cycle after 0.7 s.
  EXPECT_GT(t, kT0 + 700000);
  EXPECT_LE(t, kT0 + 704000);
  EXPECT_EQ(dm.heartbeatLossCount(), 1u);
}

TEST(DriveManager, NoBootUpWithinTheTimeoutIsAHeartbeatLoss) {
  DriveManager dm;
  dm.init(DriveManagerConfig{}, kT0);
  ArmTxQueue tx;
  dm.process(kT0 + 1999000, JointVector::Zero(), false, tx);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kNone);
  dm.process(kT0 + 2001000, JointVector::Zero(), false, tx);
  EXPECT_EQ(dm.takeEvent(), DriveEvent::kHeartbeatLoss);
}

}  // namespace
}  // namespace hri::firmware
