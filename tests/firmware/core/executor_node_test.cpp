#include "firmware/core/executor_node.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "firmware/core/test_plans.hpp"
#include "support/allocation_counter.hpp"

namespace hri::firmware {
namespace {

using canopen::DriveState;
constexpr std::uint64_t kT0 = 2000000;
constexpr std::uint64_t kPeriod = 4000;

class ExecutorNodeTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(node.init(ExecutorNodeConfig{}, kT0)); }
  // Drives answer with the given state; node 'silent' sends no heartbeat.
  void feedDrives(std::uint64_t t, DriveState s, int faulty = -1, int silent = -1) {
    for (int j = 0; j < kNumJoints; ++j) {
      const auto n = static_cast<std::uint8_t>(1 + j);
      const DriveState st = j == faulty ? DriveState::kFault : s;
      const auto pos = static_cast<std::int32_t>(home()[j] * 1e6);
      node.onArmFrame(canopen::makeTpdo1(n, {canopen::encodeStatusword(st), pos}), t);
      node.onArmFrame(canopen::makeTpdo2(n, 0), t);
      if (j != silent && (t / kPeriod) % 25 == 0) {
        node.onArmFrame(canopen::makeHeartbeat(n, canopen::NmtState::kOperational), t);
      }
    }
  }
  void run(std::uint64_t from, std::uint64_t to, DriveState s, int faulty = -1, int silent = -1) {
    for (std::uint64_t t = from; t < to; t += kPeriod) {
      feedDrives(t, s, faulty, silent);
      arm.clear();
      node.step(t, arm, host);
      CanFrame f;
      while (host.pop(f)) {
        std::uint8_t n;
        canopen::Emcy e;
        if (canopen::parseEmcy(f, n, e) && n == protocol::kExecutorNode)
          emcy.push_back(e.error_code);
        protocol::ExecutorStatus s;
        if (protocol::parseExecutorStatus(f, s)) ++status_frames;
      }
    }
  }
  static JointVector home() {
    JointVector q;
    q << 0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0;
    return q;
  }
  bool hostSawEmcy(std::uint16_t code) const {
    for (std::uint16_t c : emcy) {
      if (c == code) return true;
    }
    return false;
  }
  std::vector<std::uint16_t> emcy;
  int status_frames = 0;
  using CanFrame = protocol::CanFrame;
  ExecutorNode node;
  ArmTxQueue arm;
  HostTxQueue host;
};

TEST_F(ExecutorNodeTest, AcceptsAPlanFromFramesAndCommandsTheDrives) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  const JointPlan p = test::restEndingPlan(1, kT0 + 40000, home(), 1.0);
  protocol::PlanFrames frames;
  ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, 0, frames),
            protocol::EncodeStatus::kOk);
  for (std::size_t i = 0; i < frames.count; ++i) node.onHostFrame(frames.frames[i], kT0 + 40000);
  EXPECT_EQ(node.lastVerdict(), PlanVerdict::kAccepted);
  run(kT0 + 40000, kT0 + 200000, DriveState::kOperationEnabled);
  EXPECT_EQ(node.lastOutput().mode, ExecutorMode::kTracking);
  std::uint8_t n;
  canopen::DrivePdoCommand c;
  ASSERT_TRUE(canopen::parseRpdo1(arm[0], n, c));
  EXPECT_EQ(c.controlword, canopen::kCwEnableOperation);
  EXPECT_GT(c.target_velocity, 100000);  // 0.1 rad/s and more after 0.16 s at 1 rad/s^2
  EXPECT_EQ(status_frames, 20);          // every 10 ms for 200 ms
}

TEST_F(ExecutorNodeTest, DriveFaultQuickStopsAllDrivesAndSendsEmcy) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  emcy.clear();
  run(kT0 + 40000, kT0 + 48000, DriveState::kOperationEnabled, /*faulty=*/3);
  EXPECT_EQ(node.executor().mode(), ExecutorMode::kQuickStop);
  int quick_stops = 0;
  for (std::size_t i = 0; i < arm.size(); ++i) {
    std::uint8_t n;
    canopen::DrivePdoCommand c;
    if (canopen::parseRpdo1(arm[i], n, c)) {
      quick_stops += c.controlword == canopen::kCwQuickStop;
      EXPECT_EQ(c.target_velocity, 0);
    }
  }
  EXPECT_EQ(quick_stops, 6);  // the faulty one gets 0x00 (disable voltage)
  EXPECT_TRUE(hostSawEmcy(protocol::kEmcyDriveFault));
  EXPECT_EQ(node.executor().counters().drive_faults, 1u);
}

TEST_F(ExecutorNodeTest, HeartbeatLossQuickStops) {
  run(kT0, kT0 + 100000, DriveState::kOperationEnabled);
  emcy.clear();
  run(kT0 + 100000, kT0 + 800000, DriveState::kOperationEnabled, -1, /*silent=*/5);
  EXPECT_EQ(node.executor().mode(), ExecutorMode::kQuickStop);
  EXPECT_EQ(node.executor().counters().heartbeat_losses, 1u);
  EXPECT_TRUE(hostSawEmcy(protocol::kEmcyHeartbeat));
}

TEST_F(ExecutorNodeTest, FaultResetCommandFromTheHostClearsTheQuickStop) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled, 3);
  ASSERT_EQ(node.executor().mode(), ExecutorMode::kQuickStop);
  node.onHostFrame(protocol::makeExecutorCommand(protocol::ExecutorCommand::kResetFaults, 0),
                   kT0 + 40000);
  run(kT0 + 40000, kT0 + 44000, DriveState::kSwitchOnDisabled);
  EXPECT_EQ(node.executor().mode(), ExecutorMode::kNoPlan);
}

TEST_F(ExecutorNodeTest, StepAndFrameIntakeDoNotTouchTheHeap) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  const JointPlan p = test::restEndingPlan(1, kT0 + 40000, home(), 1.0);
  protocol::PlanFrames frames;
  ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, 0, frames),
            protocol::EncodeStatus::kOk);
  emcy.reserve(1000);
  hri::test::ScopedAllocationCounter counter;
  for (std::size_t i = 0; i < frames.count; ++i) node.onHostFrame(frames.frames[i], kT0 + 40000);
  run(kT0 + 40000, kT0 + 1200000, DriveState::kOperationEnabled);
  EXPECT_EQ(counter.count().allocations, 0u);
  EXPECT_EQ(node.lastVerdict(), PlanVerdict::kAccepted);
}

}  // namespace
}  // namespace hri::firmware
