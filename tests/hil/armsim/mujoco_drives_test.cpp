// hri-armsim --plant mujoco: the simulated CiA 402 drives with their joints moved by the MuJoCo
// Panda, driven over the loopback bus by a minimal master (NMT, controlwords, RPDO1 + SYNC every
// 4 ms) and by the executor in the in-process closed loop. What is checked is what the master
// reads back (TPDO1 / TPDO2) and the physics joint itself. Tolerances: docs/hil.md.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "hil/armsim/mujoco_joint_dynamics.hpp"
#include "hil/armsim/simulated_arm.hpp"
#include "hil/bus/loopback_bus.hpp"
#include "hil/harness/closed_loop.hpp"
#include "hil/harness/scripted_planner.hpp"
#include "support/allocation_counter.hpp"

namespace hri::armsim {
namespace {

using canopen::DriveState;

JointVector home() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}

// A pose with a large gravity load on joints 2 and 4 (upper arm forward, forearm level).
JointVector reachingForward() {
  JointVector q;
  q << 0.0, 0.7, 0.0, -1.2, 0.0, 1.9, 0.8;
  return q;
}

class MujocoDrives : public ::testing::Test {
 protected:
  void start(const JointVector& q0, const plant::DrivenArmConfig& config = {}) {
    std::string error;
    ASSERT_TRUE(physics.init(config, q0, error)) << error;
    ArmModel model;
    model.q0 = q0;
    arm.init(model, arm_side, now, &physics);
  }
  // One 4 ms bus cycle: every node's RPDO1, SYNC, then the drives advance and answer.
  void cycle(std::uint16_t cw, const JointVector& target) {
    for (int j = 0; j < kNumJoints; ++j) {
      master.send(canopen::makeRpdo1(static_cast<std::uint8_t>(j + 1),
                                     {cw, canopen::toFixed32(target[j], 1e-6)}));
    }
    master.send(canopen::makeSync());
    now += 4000;
    bus.setTime(now);
    arm.process(now);
    protocol::CanFrame f;
    while (master.receive(f, 0) == bus::BusStatus::kOk) {
      std::uint8_t node;
      canopen::DriveTpdo1 t1;
      std::int32_t v;
      if (canopen::parseTpdo1(f, node, t1) && node >= 1 && node <= kNumJoints) {
        state[node - 1] = canopen::decodeStatusword(t1.statusword);
        q_reported[node - 1] = t1.position * 1e-6;
      } else if (canopen::parseTpdo2(f, node, v) && node >= 1 && node <= kNumJoints) {
        qd_reported[node - 1] = v * 1e-6;
      }
    }
  }
  void runFor(double s, std::uint16_t cw, const JointVector& target) {
    for (int i = 0; i < std::lround(s / 0.004); ++i) cycle(cw, target);
  }
  void enable() {
    bus.setTime(now);
    arm.process(now);  // boot-up messages
    master.send(canopen::makeNmt(canopen::NmtCommand::kStart, 0));
    const JointVector zero = JointVector::Zero();
    cycle(canopen::kCwShutdown, zero);
    cycle(canopen::kCwSwitchOn, zero);
    cycle(canopen::kCwEnableOperation, zero);
    cycle(canopen::kCwEnableOperation, zero);  // the TPDOs after the last transition
    for (int j = 0; j < kNumJoints; ++j) {
      ASSERT_EQ(state[j], DriveState::kOperationEnabled) << j;
    }
  }

  bus::LoopbackBus bus{"arm0"};
  bus::LoopbackBus::Port& master = bus.addPort();
  bus::LoopbackBus::Port& arm_side = bus.addPort();
  MujocoJointDynamics physics;
  SimulatedArm arm;
  std::uint64_t now = 1000000;
  std::array<DriveState, kNumJoints> state{};
  JointVector q_reported = JointVector::Constant(NAN), qd_reported = JointVector::Constant(NAN);
};

TEST_F(MujocoDrives, ReachOperationEnabledOverTheBusAndReportThePhysicsJoints) {
  start(home());
  enable();
  // The reported position is the MuJoCo joint's, encoder-quantised (20 bits: 6e-6 rad).
  const JointVector q = physics.positions();
  EXPECT_LT((q_reported - q).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((q - home()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST_F(MujocoDrives, TrackAVelocityStepOnOneJointAfterTheDrivesLag) {
  start(home());
  enable();
  JointVector target = JointVector::Zero();
  target[3] = 0.3;  // joint 4, away from its limit
  const JointVector q_start = physics.positions();
  runFor(0.1, canopen::kCwEnableOperation, target);  // the velocity loop's lag (60 rad/s)
  double max_err = 0, max_other = 0;
  for (int i = 0; i < 125; ++i) {  // 0.5 s
    cycle(canopen::kCwEnableOperation, target);
    max_err = std::fmax(max_err, std::fabs(physics.velocities()[3] - 0.3));
    max_err = std::fmax(max_err, std::fabs(qd_reported[3] - 0.3));
    for (int j = 0; j < kNumJoints; ++j) {
      if (j != 3) max_other = std::fmax(max_other, std::fabs(physics.velocities()[j]));
    }
  }
  std::printf(
      "[ figures  ] step 0.3 rad/s on joint 4: max |qd - 0.3| %.2e rad/s after 0.1 s, "
      "other joints max |qd| %.2e rad/s, moved %.4f rad in 0.6 s\n",
      max_err, max_other, physics.positions()[3] - q_start[3]);
  EXPECT_LT(max_err, 5e-3);
  EXPECT_LT(max_other, 5e-3);  // the coupling through M(q) is fed forward and servoed out
  EXPECT_NEAR(physics.positions()[3] - q_start[3], 0.3 * 0.6, 0.01);
}

TEST_F(MujocoDrives, HoldAgainstGravityAtZeroTarget) {
  start(reachingForward());
  enable();
  const JointVector q_start = physics.positions();
  double drift = 0;
  for (int i = 0; i < 250; ++i) {  // 1 s
    cycle(canopen::kCwEnableOperation, JointVector::Zero());
    drift = std::fmax(drift, (physics.positions() - q_start).cwiseAbs().maxCoeff());
  }
  std::printf("[ figures  ] holding at zero target for 1 s: max drift %.2e rad\n", drift);
  EXPECT_LT(drift, 2e-3);
  EXPECT_GT(physics.arm().torques().cwiseAbs().maxCoeff(), 5.0);  // it is holding a real load
}

// The bound above is not loose: without the gravity feed-forward the PI loops let the arm sag
// until their integrators carry the load.
TEST_F(MujocoDrives, WithoutGravityFeedforwardTheSameHoldSags) {
  plant::DrivenArmConfig config;
  config.gravity_feedforward = false;
  start(reachingForward(), config);
  enable();
  const JointVector q_start = physics.positions();
  double drift = 0;
  for (int i = 0; i < 250; ++i) {
    cycle(canopen::kCwEnableOperation, JointVector::Zero());
    drift = std::fmax(drift, (physics.positions() - q_start).cwiseAbs().maxCoeff());
  }
  std::printf("[ figures  ] holding without gravity feed-forward: max drift %.2e rad\n", drift);
  EXPECT_GT(drift, 2e-3);
}

TEST_F(MujocoDrives, QuickStopBringsTheMujocoJointToRestAndTheBrakeHoldsIt) {
  start(home());
  enable();
  JointVector target = JointVector::Zero();
  target[0] = 0.5;
  runFor(0.3, canopen::kCwEnableOperation, target);
  ASSERT_NEAR(physics.velocities()[0], 0.5, 1e-2);
  cycle(canopen::kCwQuickStop, target);
  EXPECT_EQ(arm.drive(0).state(), DriveState::kQuickStopActive);
  runFor(0.1, canopen::kCwQuickStop, target);  // the 20 rad/s^2 ramp: 25 ms from 0.5 rad/s
  EXPECT_EQ(arm.drive(0).state(), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(physics.velocities().cwiseAbs().maxCoeff(), 0.0);  // every joint braked
  const JointVector q_stopped = physics.positions();
  runFor(0.5, canopen::kCwQuickStop, target);
  EXPECT_EQ((physics.positions() - q_stopped).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(qd_reported.cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(MujocoDrives, DriveFaultRampsTheMujocoJointToRest) {
  start(home());
  enable();
  JointVector target = JointVector::Zero();
  target[1] = -0.4;
  runFor(0.3, canopen::kCwEnableOperation, target);
  ASSERT_NEAR(physics.velocities()[1], -0.4, 1e-2);
  arm.drive(1).injectFault();
  runFor(0.01, canopen::kCwEnableOperation, target);
  EXPECT_EQ(arm.drive(1).state(), DriveState::kFaultReactionActive);
  EXPECT_LT(std::fabs(physics.velocities()[1]), 0.4);  // ramping down, not running on
  runFor(0.1, canopen::kCwEnableOperation, target);
  EXPECT_EQ(state[1], DriveState::kFault);
  EXPECT_EQ(physics.velocities()[1], 0.0);
  // The others were not told to stop (that is the executor's job): they still hold 0.
  EXPECT_EQ(arm.drive(0).state(), DriveState::kOperationEnabled);
}

// The physics step is on the drives' cycle (hri-armsim polls at up to 20 kHz): no heap there.
TEST_F(MujocoDrives, TheDrivesCycleOnPhysicsAllocatesNothing) {
  start(home());
  enable();
  JointVector target = JointVector::Zero();
  target[5] = 0.2;
  std::size_t allocations = 0;
  for (int i = 0; i < 250; ++i) {
    hri::test::ScopedAllocationCounter counter;
    cycle(canopen::kCwEnableOperation, target);
    allocations += counter.count().allocations;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_NEAR(physics.velocities()[5], 0.2, 5e-3);  // it did move
}

}  // namespace
}  // namespace hri::armsim

namespace hri::harness {
namespace {

JointVector away() {
  JointVector q;
  q << 0.6, 0.2, -0.4, -1.4, 0.5, 2.2, 0.2;
  return q;
}

struct PhysicsLoop {
  explicit PhysicsLoop(double stop_after_s = 1e9) {
    ScriptedPlannerConfig pc;
    pc.waypoints = {armsim::home(), away()};
    pc.t0_us = 1200000;
    pc.stop_after_s = stop_after_s;
    planner = std::make_unique<ScriptedPlanner>(pc);
    std::string error;
    EXPECT_TRUE(physics.init(plant::DrivenArmConfig{}, armsim::home(), error)) << error;
    ClosedLoopConfig c;
    c.arm.q0 = armsim::home();
    c.dynamics = &physics;
    loop = std::make_unique<ClosedLoop>(c, *planner);
  }
  armsim::MujocoJointDynamics physics;
  std::unique_ptr<ScriptedPlanner> planner;
  std::unique_ptr<ClosedLoop> loop;
};

TEST(ClosedLoopOnMujoco, TheExecutorTracksTheNominalMotionThroughTheDrivesAndPhysics) {
  PhysicsLoop p;
  ClosedLoop& loop = *p.loop;
  double vs_ref = 0, vs_nominal = 0;
  while (loop.now() < 8000000) {
    loop.tick();
    if (loop.now() < 1500000) continue;
    const JointVector q = p.physics.positions();
    const auto& out = loop.node().lastOutput();
    if (out.mode == firmware::ExecutorMode::kTracking) {
      vs_ref = std::fmax(vs_ref, (q - out.reference.q).cwiseAbs().maxCoeff());
    }
    vs_nominal =
        std::fmax(vs_nominal, (q - p.planner->nominal(loop.now()).q).cwiseAbs().maxCoeff());
  }
  std::printf(
      "[ figures  ] mujoco: max |q - q_ref| = %.2e rad, max |q - q_nominal| = %.2e rad, "
      "plans sent %u, accepted %u, torque-saturated steps %llu of %llu\n",
      vs_ref, vs_nominal, loop.plansSent(), loop.node().executor().counters().accepted,
      static_cast<unsigned long long>(p.physics.arm().torqueSaturatedSteps()),
      static_cast<unsigned long long>(p.physics.arm().physicsSteps()));
  EXPECT_GT(loop.node().executor().counters().accepted, 60u);
  EXPECT_EQ(loop.node().counters().plans_rejected, 0u);
  EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kTracking);
  // The ideal drives track to 3e-3 rad; the physics arm's velocity loops (60 rad/s) lag more
  // (MujocoPlant's closed loop: 0.011 rad, docs/results.md).
  EXPECT_LT(vs_ref, 1.5e-2);
  EXPECT_LT(vs_nominal, 1.5e-2);
}

TEST(ClosedLoopOnMujoco, DriveFaultQuickStopsEveryJointAndThePhysicsArmComesToRest) {
  PhysicsLoop p;
  ClosedLoop& loop = *p.loop;
  loop.runFor(2500000 - loop.now());  // moving
  ASSERT_GT(p.physics.velocities().cwiseAbs().maxCoeff(), 0.05);
  loop.arm().drive(2).injectFault();
  loop.runFor(600000);
  EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kQuickStop);
  EXPECT_EQ(p.physics.velocities().cwiseAbs().maxCoeff(), 0.0);
  for (int j = 0; j < kNumJoints; ++j) {
    const auto s = loop.arm().drive(j).state();
    EXPECT_TRUE(j == 2 ? s == canopen::DriveState::kFault
                       : s == canopen::DriveState::kSwitchOnDisabled)
        << j << " " << canopen::toString(s);
  }
}

TEST(ClosedLoopOnMujoco, WhenThePlannerStopsThePhysicsArmIsAtRestAfterTheLastPlan) {
  for (const double stop_s : {1.1, 1.9, 2.6}) {  // accelerating, cruising, braking
    PhysicsLoop p(stop_s);
    ClosedLoop& loop = *p.loop;
    loop.runFor(1200000 + static_cast<std::uint64_t>(stop_s * 1e6) + 50000);
    ASSERT_FALSE(loop.planning()) << stop_s;
    const std::uint64_t end = loop.node().executor().activePlan().plan.endTimeUs();
    loop.runFor(end + 300000 - loop.now());
    // At rest by issue 14's measure (0.01 rad/s): what is left is the velocity loops' integrators
    // closing the position lag at the plan's end through the joints' friction (a slow creep).
    EXPECT_LT(p.physics.velocities().cwiseAbs().maxCoeff(), 1e-2) << stop_s;
    EXPECT_EQ(loop.node().executor().mode(), firmware::ExecutorMode::kHolding) << stop_s;
  }
}

}  // namespace
}  // namespace hri::harness
