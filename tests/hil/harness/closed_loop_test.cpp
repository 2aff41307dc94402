// Closed loop over the loopback buses: scripted planner -> plan frames -> executor -> CiA 402
// frames -> simulated drives, in test time. Tolerances are stated in docs/firmware.md.
#include "hil/harness/closed_loop.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "hil/harness/scripted_planner.hpp"
#include "support/allocation_counter.hpp"

namespace hri::harness {
namespace {

JointVector home() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}
JointVector away() {
  JointVector q;
  q << 0.6, 0.2, -0.4, -1.4, 0.5, 2.2, 0.2;
  return q;
}

ScriptedPlannerConfig plannerConfig(double stop_after_s = 1e9) {
  ScriptedPlannerConfig c;
  c.waypoints = {home(), away()};
  c.t0_us = 1200000;  // after the drives are enabled
  c.stop_after_s = stop_after_s;
  return c;
}

ClosedLoopConfig loopConfig() {
  ClosedLoopConfig c;
  c.arm.q0 = home();
  return c;
}

struct Tracking {
  double max_vs_reference = 0;  // |q_measured - q executor reference|
  double max_vs_nominal = 0;    // |q_measured - q nominal| (planner's intent)
};

Tracking run(ClosedLoop& loop, const ScriptedPlanner& planner, std::uint64_t until_us) {
  Tracking t;
  while (loop.now() < until_us) {
    loop.tick();
    const auto& out = loop.node().lastOutput();
    if (loop.now() < 1500000) continue;  // start-up
    const JointVector q = loop.arm().positions();
    if (out.mode == firmware::ExecutorMode::kTracking) {
      t.max_vs_reference =
          std::fmax(t.max_vs_reference, (q - out.reference.q).cwiseAbs().maxCoeff());
    }
    t.max_vs_nominal =
        std::fmax(t.max_vs_nominal, (q - planner.nominal(loop.now()).q).cwiseAbs().maxCoeff());
  }
  // Figures for docs/firmware.md.
  std::printf(
      "[ figures  ] max |q - q_ref| = %.2e rad, max |q - q_nominal| = %.2e rad, "
      "plans sent %u, accepted %u\n",
      t.max_vs_reference, t.max_vs_nominal, loop.plansSent(),
      loop.node().executor().counters().accepted);
  return t;
}

TEST(ClosedLoop, TracksTheNominalMotion) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoop loop(loopConfig(), planner);
  const Tracking t = run(loop, planner, 8000000);
  EXPECT_GT(loop.node().executor().counters().accepted, 60u);
  EXPECT_EQ(loop.node().counters().plans_rejected, 0u);
  EXPECT_LT(t.max_vs_reference, 3e-3);
  EXPECT_LT(t.max_vs_nominal, 3e-3);
  EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kTracking);
}

TEST(ClosedLoop, StillTracksWithTenPercentFrameLossOnThePlanBus) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoopConfig c = loopConfig();
  c.host_faults.drop_rate = 0.10;
  c.host_faults.seed = 11;
  c.link.copies = 2;
  c.link.resend_budget = 0;  // copies alone (the repeat requests are tested below)
  ClosedLoop loop(c, planner);
  const Tracking t = run(loop, planner, 8000000);
  const auto& ctr = loop.node().executor().counters();
  EXPECT_GT(loop.hostBus().stats().dropped, 500u);
  EXPECT_GT(ctr.accepted, 30u);
  EXPECT_LT(ctr.accepted, loop.plansSent());  // some plans really were lost
  EXPECT_EQ(loop.node().counters().plans_rejected, 0u);
  EXPECT_LT(t.max_vs_reference, 3e-3);
  EXPECT_LT(t.max_vs_nominal, 3e-3);
}

// Repeat requests (docs/protocol.md "Lost frames"): one copy per plan, the executor reports
// the missing frames, the host resends them. At 10 % and 30 % loss nearly every plan arrives.
class ClosedLoopLoss : public ::testing::TestWithParam<double> {};

TEST_P(ClosedLoopLoss, ResentFramesCompleteNearlyEveryPlan) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoopConfig c = loopConfig();
  c.host_faults.drop_rate = GetParam();
  c.host_faults.seed = 11;
  ClosedLoop loop(c, planner);
  const Tracking t = run(loop, planner, 8000000);
  const auto& ctr = loop.node().executor().counters();
  const std::uint32_t sent = loop.plansSent();
  std::printf(
      "[ figures  ] drop %.0f%%: %u plans sent, %u delivered, %u accepted, %u late, "
      "%u frames resent, %u reports\n",
      100 * GetParam(), sent, loop.link().plansDelivered(), ctr.accepted,
      loop.node().counters().plans_late, loop.link().framesResent(), loop.link().transferReports());
  EXPECT_GT(loop.link().framesResent(), 0u);
  EXPECT_GE(loop.link().plansDelivered() + sent / 20, sent);  // at most 5 % lost
  EXPECT_GE(ctr.accepted + sent / 20, sent);
  EXPECT_EQ(loop.node().counters().plans_rejected, 0u);
  EXPECT_LT(t.max_vs_reference, 3e-3);
  EXPECT_LT(t.max_vs_nominal, 3e-3);
}
INSTANTIATE_TEST_SUITE_P(DropRates, ClosedLoopLoss, ::testing::Values(0.10, 0.30));

TEST(ClosedLoop, WithoutRepeatRequestsMostPlansAreLostAtTenPercent) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoopConfig c = loopConfig();
  c.host_faults.drop_rate = 0.10;
  c.host_faults.seed = 11;
  c.link.resend_budget = 0;  // the transport before repeat requests: each plan sent once
  ClosedLoop loop(c, planner);
  run(loop, planner, 8000000);
  // 0.9^36 = 2.2 % of plans arrive whole; the host knows which (no "complete" report).
  EXPECT_LT(loop.link().plansDelivered() * 5, loop.plansSent());
  EXPECT_EQ(loop.link().framesResent(), 0u);
}

TEST(ClosedLoop, CorruptedReorderedAndDuplicatedPlanFramesNeverReachTheArm) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoopConfig c = loopConfig();
  c.host_faults.corrupt_rate = 0.02;
  c.host_faults.reorder_rate = 0.05;
  c.host_faults.duplicate_rate = 0.05;
  c.host_faults.seed = 5;
  c.link.copies = 2;
  ClosedLoop loop(c, planner);
  const Tracking t = run(loop, planner, 6000000);
  EXPECT_GT(loop.hostBus().stats().corrupted, 50u);
  EXPECT_GT(loop.node().reassembler().counters().crc_errors, 50u);
  EXPECT_EQ(loop.node().counters().plans_rejected, 0u);
  EXPECT_LT(t.max_vs_nominal, 3e-3);
}

TEST(ClosedLoop, WhenThePlannerStopsTheArmIsAtRestByTheEndOfTheLastPlanEveryTime) {
  for (int trial = 0; trial < 12; ++trial) {
    // Stop at different phases of the motion (accelerating, cruising, braking, dwelling).
    const double stop_s = 0.8 + 0.37 * trial;
    ScriptedPlanner planner(plannerConfig(stop_s));
    ClosedLoopConfig c = loopConfig();
    c.host_faults.drop_rate = trial % 2 ? 0.10 : 0.0;
    c.host_faults.seed = 100 + trial;
    c.link.copies = 2;
    ClosedLoop loop(c, planner);
    loop.runFor(1200000 + static_cast<std::uint64_t>(stop_s * 1e6) + 50000);
    ASSERT_FALSE(loop.planning()) << trial;
    const std::uint64_t end = loop.node().executor().activePlan().plan.endTimeUs();
    bool moving_after_end = false;
    while (loop.now() < end + 300000) {
      loop.tick();
      if (loop.now() > end) {
        moving_after_end |= loop.node().lastOutput().qd_command.cwiseAbs().maxCoeff() != 0.0;
      }
    }
    EXPECT_FALSE(moving_after_end) << trial;  // the command is exactly zero after the end
    // The drives have settled (motor lag) well within 0.3 s; encoder resolution 1e-4 rad/s.
    EXPECT_LT(loop.arm().velocities().cwiseAbs().maxCoeff(), 1e-3) << trial;
    EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kHolding) << trial;
    EXPECT_GE(loop.node().executor().counters().plan_loss, 1u) << trial;
    EXPECT_GT(loop.link().emcyCount(), 0u) << trial;  // plan loss reported to the host
  }
}

TEST(ClosedLoop, DriveFaultQuickStopsEveryJoint) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoop loop(loopConfig(), planner);
  run(loop, planner, 2500000);  // moving
  ASSERT_GT(loop.arm().velocities().cwiseAbs().maxCoeff(), 0.05);
  loop.arm().drive(2).injectFault();
  loop.runFor(600000);
  EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kQuickStop);
  EXPECT_EQ(loop.arm().velocities().cwiseAbs().maxCoeff(), 0.0);
  for (int j = 0; j < kNumJoints; ++j) {
    const auto s = loop.arm().drive(j).state();
    EXPECT_TRUE(j == 2 ? s == canopen::DriveState::kFault
                       : s == canopen::DriveState::kSwitchOnDisabled)
        << j << " " << canopen::toString(s);
  }
  EXPECT_EQ(loop.link().lastEmcyCode() == protocol::kEmcyDriveFault || loop.link().emcyCount() > 0,
            true);
}

TEST(ClosedLoop, SilentDriveIsAHeartbeatLossAndQuickStops) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoop loop(loopConfig(), planner);
  run(loop, planner, 2500000);
  loop.arm().drive(5).setSilent(true);
  loop.runFor(800000);
  EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kQuickStop);
  EXPECT_EQ(loop.node().executor().counters().heartbeat_losses, 1u);
  EXPECT_LT(loop.arm().velocities().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ClosedLoop, ExecutorCycleAllocatesNothingAfterStartUp) {
  ScriptedPlanner planner(plannerConfig());
  ClosedLoop loop(loopConfig(), planner);
  run(loop, planner, 2000000);  // start-up, first plans
  std::size_t allocations = 0;
  for (int i = 0; i < 1000; ++i) {
    // Host and simulated drives are not firmware: only the executor's cycle is counted.
    loop.hostBus().setTime(loop.now());
    loop.armBus().setTime(loop.now());
    loop.link().poll();
    if (i % 25 == 0) {
      PlanRequest req{loop.now(), loop.now() + 12000, loop.link().ackedPlan()};
      JointPlan p;
      ASSERT_TRUE(planner.nextPlan(req, p));
      loop.link().sendPlan(p);
    }
    {
      hri::test::ScopedAllocationCounter counter;
      loop.executorCycle();
      allocations += counter.count().allocations;
    }
    loop.arm().process(loop.now());
    loop.tick();  // keeps time moving (its own host cycle is a no-op most ticks)
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(loop.node().executor().counters().accepted, 30u);
}

}  // namespace
}  // namespace hri::harness
