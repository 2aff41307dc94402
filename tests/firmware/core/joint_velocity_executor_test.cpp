#include "firmware/core/joint_velocity_executor.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "firmware/core/test_plans.hpp"
#include "support/allocation_counter.hpp"

namespace hri::firmware {
namespace {

using test::restEndingPlan;

constexpr std::uint64_t kT0 = 5000000;
constexpr std::uint64_t kPeriod = 1000;  // 1 kHz

// An ideal velocity servo: the arm moves exactly at the commanded velocity.
struct IdealArm {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  void apply(const JointVector& cmd, double dt) {
    q += cmd * dt;
    qd = cmd;
  }
};

class ExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(exec.init(cfg));
    arm.q << 0.0, 0.2, 0.0, -1.5, 0.0, 1.5, 0.0;
  }
  ExecutorOutput step(std::uint64_t t) {
    ExecutorInput in{t, arm.q, arm.qd};
    ExecutorOutput out;
    exec.process(in, out);
    arm.apply(out.qd_command, kPeriod * 1e-6);
    return out;
  }
  ExecutorConfig cfg;
  JointVelocityExecutor exec;
  IdealArm arm;
};

TEST_F(ExecutorTest, TracksAPlanWithThePaperLaw) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  PlanTrajectory t{p, {}, {}};
  t.rebuild();
  double max_err = 0;
  step(kT0);
  for (std::uint64_t time = kT0 + kPeriod; time < p.endTimeUs(); time += kPeriod) {
    const ExecutorOutput out = step(time);
    ASSERT_EQ(out.mode, ExecutorMode::kTracking);
    const JointReference r = t.sample(time);
    // q̇_c = q̇_des + q̈_des·δt, δt = 1 ms (limits inactive on this plan).
    EXPECT_NEAR(out.qd_command[0], r.qd[0] + r.qdd[0] * 1e-3, 1e-9) << time;
    max_err = std::fmax(max_err, (arm.q - t.sample(time + kPeriod).q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-3);
  EXPECT_EQ(exec.counters().accel_limited, 0u);
}

TEST_F(ExecutorTest, LawUsesTheRealElapsedTime) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  step(kT0);
  step(kT0 + 1000);
  const ExecutorOutput late = step(kT0 + 3500);  // 2.5 ms since the last step
  PlanTrajectory t{p, {}, {}};
  t.rebuild();
  const JointReference r = t.sample(kT0 + 3500);
  EXPECT_NEAR(late.qd_command[0], r.qd[0] + r.qdd[0] * 2.5e-3, 1e-9);
}

TEST_F(ExecutorTest, PlanLossPlaysTheLastPlanToRestThenHoldsZero) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.5);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  for (std::uint64_t time = kT0; time < p.endTimeUs() + 500000; time += kPeriod) {
    const ExecutorOutput out = step(time);
    if (time >= p.endTimeUs()) {
      EXPECT_EQ(out.mode, ExecutorMode::kHolding);
      EXPECT_EQ(out.qd_command.cwiseAbs().maxCoeff(), 0.0) << time;
    }
  }
  EXPECT_EQ(exec.counters().plan_loss, 1u);  // counted once per episode
  EXPECT_EQ(exec.counters().plans_completed, 1u);
  PlanTrajectory t{p, {}, {}};
  t.rebuild();
  EXPECT_LT((arm.q - t.endPosition()).cwiseAbs().maxCoeff(), 2e-3);
}

TEST_F(ExecutorTest, NoPlanRampsToZeroAtMaximumDeceleration) {
  arm.qd.setConstant(1.0);  // moving when the executor starts
  std::uint64_t time = kT0;
  ExecutorOutput out = step(time);
  EXPECT_EQ(out.mode, ExecutorMode::kNoPlan);
  arm.qd = out.qd_command;
  int steps_to_rest = 0;
  while (out.qd_command.cwiseAbs().maxCoeff() > 0 && steps_to_rest < 10000) {
    const JointVector before = out.qd_command;
    time += kPeriod;
    out = step(time);
    ++steps_to_rest;
    for (int j = 0; j < kNumJoints; ++j) {
      const double expected = std::fmax(before[j] - cfg.limits.qdd_max[j] * 1e-3, 0.0);
      EXPECT_NEAR(out.qd_command[j], expected, 1e-12);
    }
  }
  // The slowest joint (7.5 rad/s^2) needs 1/7.5 s = 134 steps.
  EXPECT_EQ(steps_to_rest, 134);
}

TEST_F(ExecutorTest, RejectsNanOutOfLimitDiscontinuousStaleAndExpiredPlans) {
  JointPlan p = restEndingPlan(5, kT0, arm.q, 1.0);
  JointPlan bad = p;
  bad.u[2][3] = NAN;
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kNotFinite);
  bad = p;
  bad.q0[1] = INFINITY;
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kNotFinite);
  bad = restEndingPlan(5, kT0, arm.q, 8.0);  // joint 2 allows 7.5 rad/s^2
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kAccelerationLimit);
  bad = restEndingPlan(5, kT0, arm.q, 5.0, 20);  // 5 steps at 5 rad/s^2: 2.5 rad/s
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kVelocityLimit);
  bad = p;
  bad.q0[3] = -0.05;  // joint 4 must stay below -0.0698
  bad.u[0].setZero();
  bad.u[7].setZero();
  bad.u[8].setZero();
  bad.u[9].setZero();
  EXPECT_EQ(exec.submitPlan(bad, kT0, bad.q0, arm.qd), PlanVerdict::kPositionLimit);
  bad = p;
  bad.u[9].setZero();  // does not brake to rest
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kNotEndingAtRest);
  bad = p;
  bad.q0[0] += 0.1;  // 10 cm away from where the arm is
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kDiscontinuous);
  bad = p;
  bad.steps = 0;
  EXPECT_EQ(exec.submitPlan(bad, kT0, arm.q, arm.qd), PlanVerdict::kBadShape);
  EXPECT_EQ(exec.submitPlan(p, p.endTimeUs(), arm.q, arm.qd), PlanVerdict::kExpired);
  EXPECT_EQ(exec.counters().accepted, 0u);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  EXPECT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kStaleId);
  // A newer plan that does not continue the one being played is refused too.
  JointPlan jump = restEndingPlan(6, kT0 + 300000, arm.q, 1.0);
  EXPECT_EQ(exec.submitPlan(jump, kT0, arm.q, arm.qd), PlanVerdict::kDiscontinuous);
  EXPECT_EQ(exec.counters().rejected[static_cast<int>(PlanVerdict::kDiscontinuous)], 2u);
}

TEST_F(ExecutorTest, AcceptsAContinuingPlanAndSwitchesAtItsStartTime) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  PlanTrajectory t{p, {}, {}};
  t.rebuild();
  const std::uint64_t t2 = kT0 + 300000;
  const JointReference r = t.sample(t2);
  JointPlan next = restEndingPlan(2, t2, r.q, 0.5);
  next.qd0 = r.qd;
  // Brake the extra velocity so that it still ends at rest.
  JointVector v = next.qd0;
  for (int k = 0; k < next.steps; ++k) v += next.u[k] * 0.1;
  next.u[9] -= v / 0.1;
  ASSERT_EQ(exec.submitPlan(next, kT0 + 100000, arm.q, arm.qd), PlanVerdict::kAccepted);
  for (std::uint64_t time = kT0; time < t2 + 2000; time += kPeriod) step(time);
  EXPECT_EQ(exec.activePlan().plan.id, 2u);
}

TEST_F(ExecutorTest, VelocityAndAccelerationLimitsBoundTheCommand) {
  // Tighten the executor to 10% of the velocity limits: a nominal plan is refused, and a command
  // never exceeds the scaled limit.
  cfg.velocity_scale = 0.1;
  ASSERT_TRUE(exec.init(cfg));
  JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);  // peaks at 0.2 rad/s < 0.2175
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  for (std::uint64_t time = kT0; time < p.endTimeUs(); time += kPeriod) {
    const ExecutorOutput out = step(time);
    EXPECT_TRUE((out.qd_command.array().abs() <= cfg.limits.qd_max.array() * 0.1 + 1e-12).all());
  }
  EXPECT_EQ(
      exec.submitPlan(restEndingPlan(2, p.endTimeUs(), arm.q, 2.0), p.endTimeUs(), arm.q, arm.qd),
      PlanVerdict::kVelocityLimit);
}

TEST_F(ExecutorTest, QuickStopLatchesRefusesPlansAndRampsToZero) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  std::uint64_t time = kT0;
  for (; time < kT0 + 300000; time += kPeriod) step(time);
  exec.quickStop(QuickStopCause::kDriveFault);
  ExecutorOutput out = step(time);
  EXPECT_TRUE(out.quick_stop);
  EXPECT_EQ(out.mode, ExecutorMode::kQuickStop);
  for (int i = 0; i < 200; ++i) out = step(time += kPeriod);
  EXPECT_EQ(out.qd_command.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(exec.submitPlan(restEndingPlan(2, time, arm.q, 1.0), time, arm.q, arm.qd),
            PlanVerdict::kQuickStopLatched);
  exec.quickStop(QuickStopCause::kHeartbeatLoss);  // already stopped: not counted twice
  EXPECT_EQ(exec.counters().drive_faults, 1u);
  exec.resetFaults();
  EXPECT_EQ(step(time += kPeriod).mode, ExecutorMode::kNoPlan);
  EXPECT_EQ(exec.submitPlan(restEndingPlan(2, time, arm.q, 1.0), time, arm.q, arm.qd),
            PlanVerdict::kAccepted);
}

TEST_F(ExecutorTest, StepAndSubmitDoNotTouchTheHeap) {
  const JointPlan p = restEndingPlan(1, kT0, arm.q, 1.0);
  hri::test::ScopedAllocationCounter counter;
  ASSERT_EQ(exec.submitPlan(p, kT0, arm.q, arm.qd), PlanVerdict::kAccepted);
  for (std::uint64_t time = kT0; time < p.endTimeUs() + 100000; time += kPeriod) step(time);
  EXPECT_EQ(counter.count().allocations, 0u);
}

TEST(ExecutorInit, RejectsUnusableConfiguration) {
  JointVelocityExecutor e;
  ExecutorConfig c;
  c.velocity_scale = 0;
  EXPECT_FALSE(e.init(c));
  c = ExecutorConfig{};
  c.limits.qdd_max[2] = NAN;
  EXPECT_FALSE(e.init(c));
  EXPECT_TRUE(e.init(ExecutorConfig{}));
}

}  // namespace
}  // namespace hri::firmware
