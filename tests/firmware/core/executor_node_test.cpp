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
        protocol::PlanTransferReport r;
        if (protocol::parsePlanTransferReport(f, r)) reports.push_back(r);
        canopen::NmtState hb;
        if (canopen::parseHeartbeat(f, n, hb) && n == protocol::kExecutorNode)
          heartbeats.push_back(hb);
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
  std::vector<protocol::PlanTransferReport> reports;
  std::vector<canopen::NmtState> heartbeats;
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
  emcy.reserve(1000);  // the test's own records: allocated before counting
  reports.reserve(1000);
  heartbeats.reserve(1000);
  hri::test::ScopedAllocationCounter counter;
  for (std::size_t i = 0; i < frames.count; ++i) node.onHostFrame(frames.frames[i], kT0 + 40000);
  run(kT0 + 40000, kT0 + 1200000, DriveState::kOperationEnabled);
  EXPECT_EQ(counter.count().allocations, 0u);
  EXPECT_EQ(node.lastVerdict(), PlanVerdict::kAccepted);
}

TEST_F(ExecutorNodeTest, SendsBootUpOnceThenOperationalHeartbeats) {
  run(kT0, kT0 + 250000, DriveState::kOperationEnabled);
  ASSERT_EQ(heartbeats.size(), 3u);  // boot-up at start, then every 100 ms
  EXPECT_EQ(heartbeats[0], canopen::NmtState::kBootUp);
  EXPECT_EQ(heartbeats[1], canopen::NmtState::kOperational);
  EXPECT_EQ(heartbeats[2], canopen::NmtState::kOperational);
}

TEST_F(ExecutorNodeTest, FaultResetIsFollowedByEmcyErrorReset) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled, 3);
  ASSERT_TRUE(hostSawEmcy(protocol::kEmcyDriveFault));
  EXPECT_FALSE(hostSawEmcy(protocol::kEmcyErrorReset));
  node.onHostFrame(protocol::makeExecutorCommand(protocol::ExecutorCommand::kResetFaults, 0),
                   kT0 + 40000);
  run(kT0 + 40000, kT0 + 200000, DriveState::kSwitchOnDisabled);
  ASSERT_EQ(emcy.size(), 2u);  // the fault, then "error reset / no error"
  EXPECT_EQ(emcy[0], protocol::kEmcyDriveFault);
  EXPECT_EQ(emcy[1], protocol::kEmcyErrorReset);
}

TEST_F(ExecutorNodeTest, RejectedPlansDoNotFloodEmcyBeyondTheInhibitTime) {
  ExecutorNodeConfig c;
  c.emcy.inhibit_100us = 5000;  // 500 ms
  ASSERT_TRUE(node.init(c, kT0));
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  // A plan every 20 ms that starts far from the arm: each one rejected (discontinuous).
  JointVector far = home();
  far[0] += 0.5;
  std::uint8_t counter = 0;
  int plans = 0;
  for (std::uint64_t t = kT0 + 40000; t < kT0 + 1040000; t += 20000) {
    const JointPlan p = test::restEndingPlan(static_cast<std::uint32_t>(1 + plans), t, far, 0.0);
    protocol::PlanFrames frames;
    ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, counter, frames),
              protocol::EncodeStatus::kOk);
    counter = static_cast<std::uint8_t>(counter + frames.count);
    for (std::size_t i = 0; i < frames.count; ++i) node.onHostFrame(frames.frames[i], t);
    ++plans;
    run(t, t + 20000, DriveState::kOperationEnabled);
  }
  ASSERT_EQ(plans, 50);
  EXPECT_EQ(node.counters().plans_rejected, 50u);
  // 1 s of rejections with a 500 ms inhibit time: 2 or 3 EMCYs, not 50; the rest merged.
  EXPECT_GE(emcy.size(), 2u);
  EXPECT_LE(emcy.size(), 3u);
  for (std::uint16_t code : emcy) EXPECT_EQ(code, protocol::kEmcyPlanRejected);
  EXPECT_GT(node.emcy().counters().merged, 0u);
}

TEST_F(ExecutorNodeTest, ReportsMissingPlanFramesAndCompletesFromTheResentOnes) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  const JointPlan p = test::restEndingPlan(1, kT0 + 80000, home(), 1.0);
  protocol::PlanFrames frames;
  ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, 7, frames),
            protocol::EncodeStatus::kOk);
  ASSERT_EQ(frames.count, 36u);
  for (std::size_t i = 0; i < frames.count; ++i) {
    if (i != 0 && i != 5 && i != 35) node.onHostFrame(frames.frames[i], kT0 + 40000);
  }
  run(kT0 + 40000, kT0 + 48000, DriveState::kOperationEnabled);
  ASSERT_EQ(reports.size(), 1u);  // after the quiet time, once
  const protocol::PlanTransferReport r = reports[0];
  EXPECT_EQ(r.base, 7);
  EXPECT_FALSE(r.complete);
  EXPECT_FALSE(r.header_seen);  // frame 0 is missing
  EXPECT_EQ(r.first, 0);
  for (std::size_t i = 0; i < 32; ++i) EXPECT_EQ(r.has(i), i != 0 && i != 5) << i;
  // Resend what it asked for: it then knows the length and asks for frame 35.
  node.onHostFrame(frames.frames[0], kT0 + 48000);
  node.onHostFrame(frames.frames[5], kT0 + 48000);
  run(kT0 + 48000, kT0 + 56000, DriveState::kOperationEnabled);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_TRUE(reports[1].header_seen);
  EXPECT_EQ(reports[1].first, 35);
  EXPECT_FALSE(reports[1].has(35));
  node.onHostFrame(frames.frames[35], kT0 + 56000);
  EXPECT_EQ(node.lastVerdict(), PlanVerdict::kAccepted);
  run(kT0 + 56000, kT0 + 100000, DriveState::kOperationEnabled);
  ASSERT_EQ(reports.size(), 3u);  // "complete", once
  EXPECT_TRUE(reports[2].complete);
  EXPECT_EQ(reports[2].base, 7);
  EXPECT_EQ(node.counters().plans_late, 0u);
}

TEST_F(ExecutorNodeTest, RepeatsAnUnansweredRequestAtMostMaxRequestsTimes) {
  run(kT0, kT0 + 40000, DriveState::kOperationEnabled);
  const JointPlan p = test::restEndingPlan(1, kT0 + 80000, home(), 1.0);
  protocol::PlanFrames frames;
  ASSERT_EQ(protocol::encodePlan(p, protocol::FrameFormat::kClassic, 0, frames),
            protocol::EncodeStatus::kOk);
  for (std::size_t i = 1; i < frames.count; ++i) node.onHostFrame(frames.frames[i], kT0 + 40000);
  run(kT0 + 40000, kT0 + 400000, DriveState::kOperationEnabled);
  EXPECT_EQ(reports.size(), PlanTransferReporterConfig{}.max_requests);
  for (const auto& r : reports) EXPECT_FALSE(r.has(0));
}

}  // namespace
}  // namespace hri::firmware
