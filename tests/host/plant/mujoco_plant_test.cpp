// The MuJoCo plant: the model is the cited one and the URDF's kinematics, the drives hold and
// track, a closed loop on physics completes moves without touching the person while moving, and
// a contact forced on purpose is measured (so the contact figures can fail).
#include "plant/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "robot/panda.hpp"
#include "sim/closed_loop_sim.hpp"

namespace hri::plant {
namespace {

PlantConfig modelConfig() {
  PlantConfig c;
  c.model_path = HRI_SOURCE_DIR "/host/plant/model/panda.xml";
  return c;
}

JointVector startPose() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8;
  return q;
}

TEST(MujocoPlant, ModelHasTheCitedMassesAndTorqueLimits) {
  MujocoPlant p;
  std::string error;
  ASSERT_TRUE(p.init(modelConfig(), nullptr, error)) << error;
  // Gaz et al. 2019, links 1..7 (docs/physics.md); hand: 0.73 kg.
  const double mass[] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(p.bodyMass("panda_link" + std::to_string(i + 1)), mass[i], 1e-6) << i;
  }
  EXPECT_NEAR(p.bodyMass("panda_hand"), 0.73, 1e-9);
  const double limit[] = {87, 87, 87, 87, 12, 12, 12};
  for (int j = 0; j < 7; ++j) EXPECT_DOUBLE_EQ(p.torqueLimit(j), limit[j]) << j;
}

TEST(MujocoPlant, ModelFramesAreTheUrdfKinematics) {
  robot::RobotDescription d;
  robot::RobotKinematics kin;
  std::string error;
  ASSERT_TRUE(robot::panda::loadDescription(d, &error) && kin.init(d, &error)) << error;
  MujocoPlant p;
  ASSERT_TRUE(p.init(modelConfig(), nullptr, error)) << error;
  const JointLimits lim = JointLimits::frankaPanda();
  for (int k = 0; k < 5; ++k) {
    planning::JointState s;
    for (int j = 0; j < 7; ++j) {
      const double f = 0.15 + 0.17 * ((k * 7 + j) % 5);
      s.q[j] = lim.q_min[j] + f * (lim.q_max[j] - lim.q_min[j]);
    }
    ASSERT_TRUE(p.reset(s, error)) << error;
    EXPECT_LT((p.tcpPosition() - kin.endEffector(s.q)).norm(), 1e-6) << "pose " << k;
  }
}

TEST(MujocoPlant, WithoutAPlanTheDrivesHoldTheArmAgainstGravity) {
  MujocoPlant p;
  std::string error;
  ASSERT_TRUE(p.init(modelConfig(), nullptr, error)) << error;
  planning::JointState s;
  s.q = startPose();
  ASSERT_TRUE(p.reset(s, error)) << error;
  p.update(1.0);
  const planning::JointState after = p.read(1.0);
  EXPECT_LT((after.q - s.q).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_LT(after.qd.cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_EQ(p.figures().physics_steps, 1000);
}

// A person standing still where the end effector will be, with a plan that drives joint 1
// through the spot and brakes to rest behind it.
class StillSphere : public HumanGeometry {
 public:
  explicit StillSphere(Eigen::Vector3d c) : c_(c) {}
  int partCount() const override { return 1; }
  HumanPartShape shape(int) const override {
    return {"hand", safety::BodyRegion::kHandFingers, 0.05, 0.0};
  }
  bool pose(double, int, Eigen::Vector3d& a, Eigen::Vector3d& b) const override {
    a = b = c_;
    return true;
  }

 private:
  Eigen::Vector3d c_;
};

TEST(MujocoPlant, AForcedContactIsRecordedWithForceAndJudgedMoving) {
  std::string error;
  planning::JointState s;
  s.q = startPose();
  // Where the TCP is with joint 1 turned 0.45 rad further.
  MujocoPlant probe;
  ASSERT_TRUE(probe.init(modelConfig(), nullptr, error)) << error;
  planning::JointState there = s;
  there.q[0] += 0.45;
  ASSERT_TRUE(probe.reset(there, error)) << error;
  const StillSphere person(probe.tcpPosition());

  MujocoPlant p;
  ASSERT_TRUE(p.init(modelConfig(), &person, error)) << error;
  ASSERT_TRUE(p.reset(s, error)) << error;
  PlanTrajectory plan;
  plan.plan.dt_us = 100000;
  plan.plan.steps = 10;  // +2 rad/s^2 for 0.5 s, then -2 rad/s^2: 0.5 rad, ends at rest
  plan.plan.q0 = s.q;
  for (int k = 0; k < 10; ++k) plan.plan.u[k][0] = k < 5 ? 2.0 : -2.0;
  plan.rebuild();
  p.write(plan, 0.0);
  p.update(1.5);
  const PlantFigures& f = p.figures();
  EXPECT_EQ(f.plans_rejected, 0);
  ASSERT_GE(f.contacts.size(), 1u);
  const ContactEvent& e = f.contacts.front();
  EXPECT_GT(e.t_start_s, 0.1);  // not touching at the start: the motion brings the contact
  EXPECT_GT(e.peak_normal_force_n, 0.0);
  EXPECT_GT(e.impulse_ns, 0.0);
  EXPECT_TRUE(e.moving) << "robot speed at touch " << e.robot_speed_at_touch_mps;
  EXPECT_GT(e.commanded_speed_at_touch_mps, kMovingContactSpeedMps);  // the plan drove it there
  EXPECT_FALSE(e.humanInitiated());
  EXPECT_GT(e.normal_speed_at_touch_mps, 0.0)
      << e.robot_link << " t " << e.t_start_s << " robot speed " << e.robot_speed_at_touch_mps
      << " robot normal " << e.robot_normal_speed_at_touch_mps << " n contacts "
      << f.contacts.size();
  EXPECT_EQ(e.human_part, "hand");
  EXPECT_GE(f.contacts_while_moving, 1);
  EXPECT_GE(f.contacts_while_plan_moving, 1);
  EXPECT_GT(f.max_contact_force_n, 0.0);
  // Judged: the transient limit of the hand region (2 x 140 N) and the energy model's speed.
  EXPECT_DOUBLE_EQ(e.iso.transient_limit_n, 280.0);
  EXPECT_GT(e.iso.speed_limit_mps, 0.0);
}

// A hand that moves at `speed` along `dir` through `through` (there at time t_at).
class MovingSphere : public HumanGeometry {
 public:
  MovingSphere(Eigen::Vector3d through, Eigen::Vector3d dir, double speed, double t_at)
      : p_(through), v_(speed * dir.normalized()), t_at_(t_at) {}
  int partCount() const override { return 1; }
  HumanPartShape shape(int) const override {
    return {"hand", safety::BodyRegion::kHandFingers, 0.05, 0.0};
  }
  bool pose(double t, int, Eigen::Vector3d& a, Eigen::Vector3d& b) const override {
    a = b = p_ + (t - t_at_) * v_;
    return true;
  }

 private:
  Eigen::Vector3d p_, v_;
  double t_at_;
};

TEST(MujocoPlant, APersonMovingIntoTheArmAtRestIsHumanInitiatedAndNotAPflViolation) {
  std::string error;
  planning::JointState s;
  s.q = startPose();
  MujocoPlant probe;
  ASSERT_TRUE(probe.init(modelConfig(), nullptr, error)) << error;
  ASSERT_TRUE(probe.reset(s, error)) << error;
  // The hand sweeps sideways at 0.5 m/s through the gripper of the arm holding still (no plan).
  const MovingSphere person(probe.tcpPosition(), Eigen::Vector3d(0, 1, 0), 0.5, 0.8);
  MujocoPlant p;
  ASSERT_TRUE(p.init(modelConfig(), &person, error)) << error;
  ASSERT_TRUE(p.reset(s, error)) << error;
  bool pushed_seen = false;
  for (int i = 0; i < 150; ++i) {
    p.update(0.01);
    pushed_seen |= p.pushedByHuman();
    EXPECT_FALSE(p.planMoving());
  }
  const PlantFigures& f = p.figures();
  ASSERT_GE(f.contacts.size(), 1u);
  EXPECT_EQ(f.contacts_while_moving, 0);
  EXPECT_EQ(f.contacts_while_plan_moving, 0);
  EXPECT_EQ(f.contacts_at_rest, static_cast<int>(f.contacts.size()));
  EXPECT_EQ(f.iso_ts_15066_violations, 0);
  EXPECT_TRUE(f.contacts.front().humanInitiated());
  EXPECT_LT(f.contacts.front().robot_speed_at_touch_mps, kMovingContactSpeedMps);
  EXPECT_GT(f.contacts.front().normal_speed_at_touch_mps, 0.3);  // the person closes at 0.5 m/s
  EXPECT_GT(f.max_contact_force_n, 0.0);  // the force is recorded all the same
  EXPECT_TRUE(pushed_seen);
}

// A hand circling at 1 m/s (5 m/s^2 centripetal), far from the robot.
class CirclingSphere : public HumanGeometry {
 public:
  int partCount() const override { return 1; }
  HumanPartShape shape(int) const override {
    return {"hand", safety::BodyRegion::kHandFingers, 0.05, 0.0};
  }
  bool pose(double t, int, Eigen::Vector3d& a, Eigen::Vector3d& b) const override {
    a = b = Eigen::Vector3d(1.5 + 0.2 * std::cos(5 * t), 0.2 * std::sin(5 * t), 0.6);
    return true;
  }
};

TEST(MujocoPlant, AYieldingPersonFollowsItsScriptWithinMillimetresWhenFree) {
  std::string error;
  const CirclingSphere person;
  MujocoPlant p;
  ASSERT_TRUE(p.init(modelConfig(), &person, error)) << error;
  planning::JointState s;
  s.q = startPose();
  ASSERT_TRUE(p.reset(s, error)) << error;
  p.update(2.0);
  const PlantFigures& f = p.figures();
  EXPECT_EQ(f.contacts.size(), 0u);
  EXPECT_GT(f.max_human_offset_m, 1e-5);   // a body with mass, not the script itself
  EXPECT_LT(f.max_human_offset_m, 0.003);  // a / w^2 = 5 / 3600 m = 1.4 mm
  std::printf("free yielding hand: max offset from its script %.2f mm\n",
              1e3 * f.max_human_offset_m);
}

// The person's hand sweeps through the gripper of the arm at rest: the kinematic hand goes on
// regardless and pushes with whatever force it takes; the yielding hand stops at the arm, pushes
// with at most its muscles' 150 N plus the impact of its own 0.6 kg.
TEST(MujocoPlant, AYieldingPersonPushesTheArmWithBoundedForce) {
  std::string error;
  planning::JointState s;
  s.q = startPose();
  MujocoPlant probe;
  ASSERT_TRUE(probe.init(modelConfig(), nullptr, error)) << error;
  ASSERT_TRUE(probe.reset(s, error)) << error;
  const MovingSphere person(probe.tcpPosition(), Eigen::Vector3d(0, 1, 0), 0.5, 0.8);
  double peak[2] = {0, 0}, offset[2] = {0, 0};
  for (const bool kinematic : {false, true}) {
    PlantConfig c = modelConfig();
    c.kinematic_human = kinematic;
    MujocoPlant p;
    ASSERT_TRUE(p.init(c, &person, error)) << error;
    ASSERT_TRUE(p.reset(s, error)) << error;
    p.update(1.5);
    const PlantFigures& f = p.figures();
    ASSERT_GE(f.contacts.size(), 1u) << "kinematic " << kinematic;
    EXPECT_EQ(f.contacts_while_moving, 0) << "kinematic " << kinematic;
    peak[kinematic] = f.max_contact_force_n;
    offset[kinematic] = f.max_human_offset_m;
  }
  std::printf(
      "push: peak force yielding %.1f N, kinematic %.1f N; yielding hand held back %.3f m\n",
      peak[0], peak[1], offset[0]);
  const double bound = YieldingHumanConfig{}.max_force_n;
  EXPECT_LT(peak[0], 1.5 * bound) << "yielding peak " << peak[0];
  EXPECT_GT(peak[0], 0.5 * bound);  // it does push: up to its muscles' force
  EXPECT_GT(peak[1], 2.0 * peak[0]) << "kinematic peak " << peak[1];
  EXPECT_GT(offset[0], 0.05);  // held back by the arm while the script went on
  EXPECT_EQ(offset[1], 0.0);
}

TEST(MujocoPlant, AFullHumanAssemblyReplayIsTheRecordedPerson) {
  // The physics plant's person is the recorded right arm (tests/data/human-assembly-arm).
  sim::SimConfig cfg = sim::defaultSimConfig();
  cfg.plant = "mujoco";
  cfg.human = "arm";
  cfg.duration_s = 3.5;
  cfg.seed = 1;
  const sim::SimReport r = sim::runSimulation(
      cfg, "replay:" HRI_SOURCE_DIR
           "/tests/data/human-assembly-arm/task1_human2_trial1_lines801-860.txt");
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.plant_figures.has_value());
  EXPECT_EQ(r.human_arm_source, "recorded");
  EXPECT_EQ(r.plant_figures->physics_steps, 3500);
  EXPECT_EQ(r.plant_figures->contacts_while_moving, 0);
  EXPECT_EQ(r.iso_ts_15066_violations, 0);
  // The person's parts follow the recording (free, they lag it by millimetres).
  EXPECT_LT(r.plant_figures->max_human_offset_m, 0.05);
}

TEST(MujocoPlant, ClosedLoopOnPhysicsCompletesMovesWithoutContactWhileMoving) {
  sim::SimConfig cfg = sim::defaultSimConfig();
  cfg.plant = "mujoco";
  cfg.duration_s = 8.0;
  cfg.seed = 3;
  const sim::SimReport r = sim::runSimulation(cfg, "reach-across");
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.plant_figures.has_value());
  EXPECT_EQ(r.plant, "mujoco");
  EXPECT_GE(r.tasks_completed, 1);
  EXPECT_EQ(r.plant_figures->contacts_while_moving, 0);
  EXPECT_EQ(r.iso_ts_15066_violations, 0);
  EXPECT_EQ(r.plant_figures->plans_rejected, 0);
  EXPECT_EQ(r.joint_limit_violations, 0);
  EXPECT_EQ(r.plant_figures->physics_steps, 8000);
  EXPECT_GT(r.plant_figures->max_tracking_error_rad, 0.0);  // physics, not the ideal arm
  EXPECT_LT(r.plant_figures->max_tracking_error_rad, 0.05);
}

// The host dies mid-motion: no plan arrives any more, the executor plays the last one to its end
// (it ends at rest) and the physical arm comes to rest with it.
TEST(MujocoPlant, HostKilledMidMotionTheArmIsAtRestByTheEndOfTheLastPlan) {
#if defined(HRI_SANITIZED)
  const std::vector<double> kills = {2.91};  // sanitizer builds run ~10x slower
#else
  const std::vector<double> kills = {1.37, 2.91};
#endif
  for (const double kill : kills) {
    sim::SimConfig cfg = sim::defaultSimConfig();
    cfg.plant = "mujoco";
    cfg.host_stops_at_s = kill;
    cfg.duration_s = kill + 2.6;  // a plan lasts at most 2 s
    const sim::SimReport r = sim::runSimulation(cfg, "none");
    ASSERT_TRUE(r.error.empty()) << r.error;
    ASSERT_TRUE(r.plant_figures.has_value());
    EXPECT_LE(r.last_plan_end_s, kill + 2.0 + 1e-9);
    EXPECT_GT(r.last_plan_end_s, kill - 0.1);
    // The plan ends at rest; the physical arm, braked hard at its end, rings out within 0.25 s
    // (measured: under 0.07 rad/s at the end, below 0.01 rad/s 0.1-0.2 s later).
    EXPECT_LT(r.max_speed_after_last_plan_end, 0.1) << "kill at " << kill;
    EXPECT_LT(r.settle_after_last_plan_end_s, 0.25) << "kill at " << kill;
    EXPECT_EQ(r.plant_figures->plans_rejected, 0);
  }
}

// The ring-out after a hard brake is the PI integrator releasing the braking torque it carried:
// with the arm's inertia fed forward for the commanded acceleration (M(q) q̈, the model-based
// joint controller's torque offset) the drive no longer needs the integrator for it and the arm
// is at rest when its plan is. The command-derivative feed-forward with the tuned diagonal
// inertia alone does not remove it (the joints' coupling through M carries most of it).
TEST(MujocoPlant, ModelFeedforwardRemovesTheRingOutAfterTheBrake) {
  const double kill = 2.91;  // during the fast part of a move (docs/results.md)
  auto run = [&](DriveFeedforward ff) {
    sim::SimConfig cfg = sim::defaultSimConfig();
    cfg.plant = "mujoco";
    cfg.host_stops_at_s = kill;
    cfg.duration_s = kill + 2.6;
    cfg.drive_feedforward = ff;
    return sim::runSimulation(cfg, "none");
  };
  const sim::SimReport pi = run(DriveFeedforward::kNone);
  const sim::SimReport model = run(DriveFeedforward::kModel);
  ASSERT_TRUE(pi.error.empty()) << pi.error;
  ASSERT_TRUE(model.error.empty()) << model.error;
  // Measured: PI alone 0.068 rad/s after the plan's end, settling 0.16 s later; model 0.0069.
  EXPECT_GT(pi.max_speed_after_last_plan_end, 0.03);
  EXPECT_GT(pi.settle_after_last_plan_end_s, 0.05);
  EXPECT_LT(model.max_speed_after_last_plan_end, 0.01);
  EXPECT_EQ(model.settle_after_last_plan_end_s, 0.0);
  EXPECT_LT(model.plant_figures->max_tracking_error_rad, pi.plant_figures->max_tracking_error_rad);
}

TEST(DriveFeedforward, NamesRoundTripAndUnknownIsRefused) {
  for (const DriveFeedforward f :
       {DriveFeedforward::kNone, DriveFeedforward::kCommand, DriveFeedforward::kModel}) {
    DriveFeedforward back =
        f == DriveFeedforward::kNone ? DriveFeedforward::kModel : DriveFeedforward::kNone;
    ASSERT_TRUE(parseDriveFeedforward(toString(f), back));
    EXPECT_EQ(back, f);
  }
  DriveFeedforward out = DriveFeedforward::kCommand;
  EXPECT_FALSE(parseDriveFeedforward("Model", out));
  EXPECT_FALSE(parseDriveFeedforward("", out));
  EXPECT_EQ(out, DriveFeedforward::kCommand);
}

}  // namespace
}  // namespace hri::plant
