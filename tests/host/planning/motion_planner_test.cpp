#include "planning/motion_planner.hpp"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "planning/behaviour.hpp"
#include "robot/panda.hpp"
#include "support/allocation_counter.hpp"

namespace hri::planning {
namespace {

class MotionPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot::RobotDescription d;
    std::string err;
    ASSERT_TRUE(robot::panda::loadDescription(d, &err)) << err;
    ASSERT_TRUE(kin_.init(d, &err)) << err;
    const auto& lim = kin_.limits();
    bounds_.q_min = lim.lower.array() + 0.01;
    bounds_.q_max = lim.upper.array() - 0.01;
    bounds_.qd_max = JointVector::Constant(1.2).cwiseMin(lim.velocity);
    bounds_.qdd_max = 0.5 * lim.acceleration;
    bounds_.ee_speed_max = 0.8;
    bounds_.d_safe = 0.1;
    pick_ << -0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
    place_ << 0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
    task_cfg_.poses = {pick_, place_};
    task_cfg_.nominal_joint_speed = 1.2;
  }

  // Executes plans exactly (ideal arm) for `cycles` and checks every plan.
  void runAndCheck(MotionPlanner& planner, int cycles, const HandForecast& hand, int* optimal) {
    JointState s;
    s.q = pick_;
    TaskReference task;
    task.init(task_cfg_, 0.0, s.q);
    *optimal = 0;
    for (int c = 0; c < cycles; ++c) {
      const double t = 0.1 * c;
      task.update(t, s);
      PlanTrajectory plan;
      const PlanCycleStats st = planner.plan(t, s, task, hand, plan);
      *optimal += st.source == PlanSource::kOptimal;
      ASSERT_EQ(plan.plan.steps, 10);
      EXPECT_TRUE(planning::endsAtRest(plan, 1e-6)) << "cycle " << c << " " << toString(st.source);
      EXPECT_LE((plan.q_k[0] - s.q).norm(), 1e-9) << "a plan starts where the arm is";
      for (int k = 0; k < plan.plan.steps; ++k) {
        EXPECT_TRUE((plan.plan.u[k].cwiseAbs().array() <= bounds_.qdd_max.array() + 1e-6).all());
      }
      for (int k = 1; k <= plan.plan.steps; ++k) {
        EXPECT_TRUE((plan.q_k[k].array() >= bounds_.q_min.array() - 1e-6).all());
        EXPECT_TRUE((plan.q_k[k].array() <= bounds_.q_max.array() + 1e-6).all());
        if (st.source == PlanSource::kOptimal) {
          EXPECT_TRUE((plan.qd_k[k].cwiseAbs().array() <= bounds_.qd_max.array() + 1e-6).all())
              << "cycle " << c << " step " << k;
        }
      }
      s = planning::stateAt(plan, 0.1);
    }
    moves_ = task.movesCompleted();
  }

  // A per-frame planner (any_start_time) and the arm it plans for.
  struct PerFrameRun {
    PerFrameRun(const robot::RobotKinematics& kin, const MpcBounds& bounds)
        : planner(kin, [] {
            PlannerSettings ps;
            ps.any_start_time = true;
            return ps;
          }()) {
      planner.setBounds(bounds);
    }
    MotionPlanner planner;
    JointState s;
    TaskReference task;
    PlanTrajectory plan;
    double t = 0.0;
  };
  // From rest at the pick pose without a hand, a plan every 40 ms for 0.8 s: the arm is then
  // moving; r's state, task, plan and time are where it is.
  void getMovingEvery40ms(PerFrameRun& r) {
    startAtPick(r.s, r.task);
    const HandForecast none;
    for (int c = 0; c < 20; ++c) {
      r.task.update(r.t, r.s);
      const PlanCycleStats st = r.planner.plan(r.t, r.s, r.task, none, r.plan);
      ASSERT_EQ(st.source, PlanSource::kOptimal);
      EXPECT_EQ(st.started_before_s, 0.0);
      r.s = planning::stateAt(r.plan, 0.04);
      r.t += 0.04;
    }
    ASSERT_GT(r.s.qd.lpNorm<Eigen::Infinity>(), 0.3);
  }

  // A 0.3 m hand forecast on the end effector at q for the whole horizon: no plan can keep
  // d_safe from it.
  HandForecast engulfing(const JointVector& q) const {
    HandForecast f;
    f.present = true;
    for (int k = 0; k <= 10; ++k) {
      f.center[k] = kin_.endEffector(q);
      f.radius[k] = 0.3;
    }
    return f;
  }

  // The arm at rest at the pick pose, the task starting there.
  void startAtPick(JointState& s, TaskReference& task) const {
    s = JointState{};
    s.q = pick_;
    task.init(task_cfg_, 0.0, s.q);
  }
  Eigen::Vector3d pathMiddle() const { return kin_.endEffector(0.5 * (pick_ + place_)); }

  const robot::JointLimitVectors& lim() const { return kin_.limits(); }

  robot::RobotKinematics kin_;
  MpcBounds bounds_;
  JointVector pick_, place_;
  TaskConfig task_cfg_;
  int moves_ = 0;
};

TEST_F(MotionPlannerTest, WithoutHandTracksTheTaskAndEveryPlanEndsAtRest) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  int optimal = 0;
  runAndCheck(planner, 80, HandForecast{}, &optimal);
  EXPECT_EQ(optimal, 80);
  EXPECT_GE(moves_, 2);  // pick -> place -> pick within 8 s
}

TEST_F(MotionPlannerTest, PlansKeepRobotVerticesBeyondThePlanesByDsafe) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  // A hand hovering above the middle of the path, close enough to shape the motion.
  HandForecast hand;
  hand.present = true;
  const Eigen::Vector3d mid = kin_.endEffector(0.5 * (pick_ + place_));
  for (int k = 0; k <= 10; ++k) {
    hand.center[k] = mid + Eigen::Vector3d(0.05, 0.0, 0.25);
    hand.radius[k] = 0.08;
  }
  JointState s;
  s.q = pick_;
  TaskReference task;
  task.init(task_cfg_, 0.0, s.q);
  int checked = 0;
  for (int c = 0; c < 60; ++c) {
    task.update(0.1 * c, s);
    PlanTrajectory plan;
    const PlanCycleStats st = planner.plan(0.1 * c, s, task, hand, plan);
    ASSERT_TRUE(planning::endsAtRest(plan, 1e-6));
    if (st.source == PlanSource::kOptimal) {
      // The true (nonlinear) vertices of the plan at each step against that step's plane: the
      // linearisation error after Algorithm 1 is a few mm at most.
      for (int k = 1; k < plan.plan.steps; ++k) {
        const SeparatingPlane& pl = planner.planes()[k];
        if (!pl.valid) continue;
        robot::VertexSet v;
        kin_.computeVertices(plan.q_k[k], v);
        for (int i = 0; i < v.count; ++i) {
          // At least the relaxed floor (3 cm); the linearisation error of Algorithm 1 is a few mm
          // on the first steps (what is executed before the next plan) and grows along the horizon.
          const double floor = std::min(bounds_.d_safe, 0.03);
          const double tolerance = k <= 2 ? 0.005 : 0.02;
          EXPECT_GE(pl.a.dot(v.position[i]) - pl.b - v.radius[i], floor - tolerance)
              << "cycle " << c << " step " << k << " vertex " << i;
          ++checked;
        }
      }
    }
    s = planning::stateAt(plan, 0.1);
  }
  EXPECT_GT(checked, 1000);
}

// The hand moves from one side of the resting arm to the other. A warm-started separating plane
// can turn only ~37° per solve (its norm band), so the previous planes face the wrong way; before
// the fix they were kept, the MPC was infeasible from its first iteration (so the planes were not
// re-solved either) and stayed infeasible with the hand far away: the HIL stall of docs/hil.md.
// Non-separating warm planes are now re-solved from the centroid direction.
TEST_F(MotionPlannerTest, PlanesRecoverWhenTheHandMovesToTheOtherSide) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  TaskReference task;
  startAtPick(s, task);
  const Eigen::Vector3d ee = kin_.endEffector(s.q);
  const Eigen::Vector3d side = ee.cross(Eigen::Vector3d::UnitZ()).normalized();
  auto handAt = [&](const Eigen::Vector3d& c) {
    HandForecast f;
    f.present = true;
    for (int k = 0; k <= 10; ++k) {
      f.center[k] = c;
      f.radius[k] = 0.06;
    }
    return f;
  };
  PlanTrajectory plan;
  for (int c = 0; c < 5; ++c) {  // the arm held at rest; the hand on one side
    const PlanCycleStats st = planner.plan(0.0, s, task, handAt(ee + 0.3 * side), plan);
    ASSERT_EQ(st.source, PlanSource::kOptimal) << "cycle " << c;
  }
  int optimal = 0;
  double margin = -1;
  for (int c = 0; c < 2; ++c) {  // now on the other side
    const PlanCycleStats st = planner.plan(0.0, s, task, handAt(ee - 0.3 * side), plan);
    optimal += st.source == PlanSource::kOptimal;
    margin = st.min_plane_margin;
    if (c == 0) {
      EXPECT_GT(st.plane_reseeds, 0);
    }
  }
  EXPECT_EQ(optimal, 2);
  EXPECT_GT(margin, bounds_.d_safe);
}

TEST_F(MotionPlannerTest, InfeasibleMpcKeepsThePreviousPlanShifted) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  s.q = pick_;
  TaskReference task;
  task.init(task_cfg_, 0.0, s.q);
  PlanTrajectory plan;
  HandForecast none;
  for (int c = 0; c < 8; ++c) {  // get moving
    task.update(0.1 * c, s);
    ASSERT_EQ(planner.plan(0.1 * c, s, task, none, plan).source, PlanSource::kOptimal);
    s = planning::stateAt(plan, 0.1);
  }
  ASSERT_GT(s.qd.lpNorm<Eigen::Infinity>(), 0.5);
  // A velocity bound the arm cannot meet within one step makes the MPC infeasible; the hand is
  // nowhere near, so the previous plan (which ends at rest) goes on, shifted by one step.
  MpcBounds tight = bounds_;
  tight.qd_max = JointVector::Constant(1e-3);
  planner.setBounds(tight);
  const PlanTrajectory before = plan;
  PlanTrajectory fallback;
  PlanCycleStats st = planner.plan(0.8, s, task, none, fallback);
  EXPECT_EQ(st.source, PlanSource::kShiftedPrevious);
  EXPECT_EQ(st.mpc_status, qp::QpStatus::kInfeasible);
  EXPECT_FALSE(st.fixed_part_stop);
  EXPECT_TRUE(st.infeasible_certified) << "a solver verdict comes with a certificate that checks";
  const PlanTrajectory expected = planning::shiftedByOneStep(before);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(fallback.plan.u[k], expected.plan.u[k]);
  EXPECT_TRUE(planning::endsAtRest(fallback, 1e-6));
  // The arm slows down along its last plans until the tight bound can be met again.
  for (int c = 0; c < 12; ++c) {
    s = planning::stateAt(fallback, 0.1);
    st = planner.plan(0.9 + 0.1 * c, s, task, none, fallback);
  }
  EXPECT_EQ(st.source, PlanSource::kOptimal);
  EXPECT_LE(planning::stateAt(fallback, 0.0).qd.lpNorm<Eigen::Infinity>(), 1e-3 + 1e-9);
}

// Per-frame planning: a plan 40 ms after the previous one. When the MPC fails, the fallback is
// the previous plan itself, continued from where the arm is on it (started_before_s = 40 ms),
// not a plan one Δt on (which would start 60 ms ahead of the arm and jump).
TEST_F(MotionPlannerTest, AnyStartTimeFallbackContinuesThePreviousPlan) {
  PerFrameRun run(kin_, bounds_);
  ASSERT_NO_FATAL_FAILURE(getMovingEvery40ms(run));
  auto& [planner, s, task, plan, t] = run;
  HandForecast none;
  MpcBounds tight = bounds_;
  tight.qd_max = JointVector::Constant(1e-3);
  planner.setBounds(tight);
  const PlanTrajectory before = plan;
  PlanTrajectory fallback;
  PlanCycleStats st = planner.plan(t, s, task, none, fallback);
  ASSERT_EQ(st.source, PlanSource::kShiftedPrevious);
  EXPECT_NEAR(st.started_before_s, 0.04, 1e-9);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(fallback.plan.u[k], before.plan.u[k]);
  const JointState at = planning::stateAt(fallback, st.started_before_s);
  EXPECT_LT((at.q - s.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((at.qd - s.qd).cwiseAbs().maxCoeff(), 1e-12);
  // 80 ms later (120 ms into that plan): one whole step on, 20 ms into it; the same motion.
  s = planning::stateAt(fallback, st.started_before_s + 0.08);
  st = planner.plan(t + 0.08, s, task, none, fallback);
  ASSERT_EQ(st.source, PlanSource::kShiftedPrevious);
  EXPECT_NEAR(st.started_before_s, 0.02, 1e-9);
  const JointState at2 = planning::stateAt(fallback, st.started_before_s);
  EXPECT_LT((at2.q - s.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((at2.qd - s.qd).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(planning::endsAtRest(fallback, 1e-6));
}

// Per-frame planning with the hand on the arm: every plan 1/30 s apart is infeasible and the arm
// brakes. The stop must be continued, not remade from the arm's state every frame: remade, its
// last step (-q̇/Δt) restarts each time, the arm loses only a third of its speed per frame and
// creeps on into the hand (issue 12, the frame campaign's collisions while moving).
TEST_F(MotionPlannerTest, AnyStartTimeContinuesAStopInProgress) {
  PerFrameRun run(kin_, bounds_);
  ASSERT_NO_FATAL_FAILURE(getMovingEvery40ms(run));
  auto& [planner, s, task, plan, t] = run;
  const HandForecast engulf = engulfing(s.q);
  PlanTrajectory stop;
  PlanCycleStats st = planner.plan(t, s, task, engulf, stop);
  ASSERT_EQ(st.source, PlanSource::kBraking);
  ASSERT_EQ(st.started_before_s, 0.0);
  int rest_step = 0;  // the first knot at rest: the stop is complete there
  const int steps = stop.plan.steps;
  while (rest_step < steps && stop.qd_k[rest_step].lpNorm<Eigen::Infinity>() > 1e-12) ++rest_step;
  ASSERT_LT(rest_step, steps);
  const double rest_t = t + rest_step * stepSeconds(stop);
  const double frame = 1.0 / 30.0;
  double in_plan = 0.0;
  for (int f = 0; f < 15; ++f) {  // half a second of frames
    s = planning::stateAt(stop, in_plan + frame);
    t += frame;
    st = planner.plan(t, s, task, engulf, stop);
    ASSERT_EQ(st.source, PlanSource::kBraking) << "frame " << f;
    in_plan = st.started_before_s;
    const JointState at = planning::stateAt(stop, in_plan);
    EXPECT_LT((at.q - s.q).cwiseAbs().maxCoeff(), 1e-9) << "frame " << f;
    EXPECT_LT((at.qd - s.qd).cwiseAbs().maxCoeff(), 1e-9) << "frame " << f;
    EXPECT_TRUE(planning::endsAtRest(stop, 1e-9));
    if (t >= rest_t + 1e-9) {
      EXPECT_LE(s.qd.lpNorm<Eigen::Infinity>(), 1e-12)
          << "still moving " << t - rest_t << " s after the stop";
    }
  }
}

TEST_F(MotionPlannerTest, BrakesWhenTheHandIsPredictedOnThePreviousPath) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  s.q = pick_;
  TaskReference task;
  task.init(task_cfg_, 0.0, s.q);
  PlanTrajectory plan;
  HandForecast none;
  for (int c = 0; c < 8; ++c) {
    task.update(0.1 * c, s);
    ASSERT_EQ(planner.plan(0.1 * c, s, task, none, plan).source, PlanSource::kOptimal);
    s = planning::stateAt(plan, 0.1);
  }
  // The hand engulfs the end effector: infeasible, and the old plan would move into the hand.
  const HandForecast engulf = engulfing(s.q);
  PlanTrajectory stop;
  const PlanCycleStats st = planner.plan(0.8, s, task, engulf, stop);
  EXPECT_EQ(st.source, PlanSource::kBraking);
  EXPECT_TRUE(planning::endsAtRest(stop, 1e-9));
  EXPECT_LT(stop.plan.steps * stepSeconds(stop), 1.01);
  for (int k = 0; k < stop.plan.steps; ++k) {
    EXPECT_TRUE((stop.plan.u[k].cwiseAbs().array() <= bounds_.qdd_max.array() + 1e-12).all());
  }
  // Braking stops sooner than the old plan would have.
  int rest_step = 0;
  while (rest_step < stop.plan.steps && stop.qd_k[rest_step].norm() > 1e-9) ++rest_step;
  EXPECT_LE(rest_step, 4);
}

TEST_F(MotionPlannerTest, BrakesWhenTheFirstPlanIsInfeasible) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  s.q = pick_;
  s.qd = JointVector::Constant(0.3);
  TaskReference task;
  task.init(task_cfg_, 0.0, s.q);
  const HandForecast engulf = engulfing(s.q);
  PlanTrajectory plan;
  const PlanCycleStats st = planner.plan(0.0, s, task, engulf, plan);
  EXPECT_EQ(st.source, PlanSource::kBraking);
  EXPECT_TRUE(planning::endsAtRest(plan, 1e-9));
  for (int k = 0; k < plan.plan.steps; ++k) {
    EXPECT_TRUE((plan.plan.u[k].cwiseAbs().array() <= bounds_.qdd_max.array() + 1e-12).all());
  }
}

// A hand at a vertex no joint moves (on joint 1's axis): no plan can give it clearance, so the
// MPC is not solved at all (MpcResult::fixed_part_row) and the arm stops on its fallback. A hand
// as close to a vertex the joints do move is a QP for the solver.
TEST_F(MotionPlannerTest, HandAtAPartNoJointMovesStopsWithoutASolve) {
  robot::VertexSet v;
  robot::VertexJacobians jac;
  kin_.computeVerticesAndJacobians(pick_, v, jac);
  int fixed = -1;
  for (int i = 0; i < v.count && fixed < 0; ++i) {
    if (jac.jacobian[i].lpNorm<Eigen::Infinity>() <= 1e-12) fixed = i;
  }
  ASSERT_GE(fixed, 0) << "the Panda model has vertices on joint 1's axis";
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  TaskReference task;
  startAtPick(s, task);
  HandForecast at_fixed;
  at_fixed.present = true;
  const Eigen::Vector3d beside =
      v.position[fixed] + Eigen::Vector3d(v.radius[fixed] + 0.06, 0.0, 0.0);  // 6 cm < d_safe
  for (int k = 0; k <= 10; ++k) {
    at_fixed.center[k] = beside;
    at_fixed.radius[k] = 0.05;
  }
  PlanTrajectory plan;
  const PlanCycleStats st = planner.plan(0.0, s, task, at_fixed, plan);
  EXPECT_TRUE(st.fixed_part_stop);
  EXPECT_TRUE(st.infeasible_certified);
  EXPECT_EQ(st.mpc_status, qp::QpStatus::kInfeasible);
  EXPECT_EQ(st.qp_iterations, 0) << "nothing for the solver to find";
  EXPECT_NE(st.source, PlanSource::kOptimal);
  EXPECT_TRUE(planning::endsAtRest(plan, 1e-9));
}

TEST(EeSpeedPolytope, IsInsideTheBallOfVmax) {
  // Every boundary point of {v : |dᵢᵀv| ≤ 1/r} lies within the unit ball, and the scale is not
  // loose: some direction comes within 0.2% of the ball.
  const auto& d = eeSpeedDirections();
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  double largest = 0.0;
  for (int s = 0; s < 200000; ++s) {
    const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    double m = 0.0;
    for (const Eigen::Vector3d& di : d) m = std::max(m, std::abs(di.dot(u)));
    const double boundary = 1.0 / (kEePolytopeCircumradius * m);  // |v| where the ray leaves it
    largest = std::max(largest, boundary);
    ASSERT_LE(boundary, 1.0) << u.transpose();
  }
  EXPECT_GT(largest, 0.998);
}

TEST_F(MotionPlannerTest, EndEffectorSpeedStaysBelowVmaxWhileAvoiding) {
  for (const double vmax : {0.35, 0.8}) {
    MpcBounds b = bounds_;
    b.ee_speed_max = vmax;
    b.qd_max = lim().velocity;  // the EE row, not the joint bounds, must be what limits
    MotionPlanner planner(kin_, PlannerSettings{});
    planner.setBounds(b);
    HandForecast hand;
    hand.present = true;
    const Eigen::Vector3d mid = pathMiddle();
    JointState s;
    TaskReference task;
    startAtPick(s, task);
    double peak = 0.0;
    for (int c = 0; c < 60; ++c) {
      for (int k = 0; k <= 10; ++k) {  // a hand drifting across the path: plans bend around it
        hand.center[k] = mid + Eigen::Vector3d(0.12, -0.3 + 0.01 * (c + k), 0.1);
        hand.radius[k] = 0.07;
      }
      task.update(0.1 * c, s);
      PlanTrajectory plan;
      planner.plan(0.1 * c, s, task, hand, plan);
      robot::PositionJacobian Je;
      for (int j = 0; j <= 20; ++j) {  // the executed first step, finely sampled
        const JointState x = planning::stateAt(plan, 0.005 * j);
        kin_.endEffectorJacobian(x.q, Je);
        peak = std::max(peak, (Je * x.qd).norm());
      }
      s = planning::stateAt(plan, 0.1);
    }
    // Only the linearisation of J_ee over one step is left: 2% of v_max.
    EXPECT_LE(peak, 1.02 * vmax) << "v_max " << vmax;
    EXPECT_GT(peak, 0.8 * vmax) << "the limit should be reached, v_max " << vmax;
  }
}

TEST_F(MotionPlannerTest, ForecastConflictIsCheckedBetweenTheKnots) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  PlanTrajectory still;
  still.plan.steps = 10;
  still.plan.dt_us = 100000;
  for (int k = 0; k <= 10; ++k) {
    still.q_k[k] = pick_;
    still.qd_k[k].setZero();
    if (k < 10) still.plan.u[k].setZero();
  }
  const Eigen::Vector3d ee = kin_.endEffector(pick_);
  // A fast hand (3 m/s) that is 0.15 m to one side of the end effector at step 4 and 0.15 m to
  // the other at step 5: far from it at every knot, through it in between.
  HandForecast hand;
  hand.present = true;
  for (int k = 0; k <= 10; ++k) {
    hand.center[k] =
        ee + Eigen::Vector3d(0.0, k <= 4 ? 0.15 + 0.3 * (4 - k) : -0.15 - 0.3 * (k - 5), 0.0);
    hand.radius[k] = 0.02;
  }
  EXPECT_TRUE(planner.conflictsWithForecast(still, hand));
  // The same hand passing 0.5 m further out, on the person's side: no conflict.
  for (int k = 0; k <= 10; ++k) hand.center[k].x() += 0.5;
  EXPECT_FALSE(planner.conflictsWithForecast(still, hand));
}

// --human arm: limb spheres behind the hand are part of each step's obstacle. A hand far away
// with its "elbow" hovering over the middle of the path: the robot keeps the plane margin from
// the elbow sphere, which without the limb point it would pass through.
TEST_F(MotionPlannerTest, LimbPointsArePartOfTheObstacle) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  const Eigen::Vector3d elbow = pathMiddle() + Eigen::Vector3d(0.0, 0.0, 0.05);
  const double r = 0.08;
  HandForecast f;
  f.present = true;
  f.limb_points = 2;
  for (int k = 0; k <= 10; ++k) {
    f.center[k] = pathMiddle() + Eigen::Vector3d(1.2, 0.0, 0.6);  // the hand: out of the way
    f.radius[k] = 0.06;
    f.limb_center[0][k] = elbow;  // elbow
    f.limb_radius[0][k] = r;
    f.limb_center[1][k] = elbow + Eigen::Vector3d(0.6, 0.0, 0.3);  // shoulder
    f.limb_radius[1][k] = r;
  }
  JointState s;
  TaskReference task;
  startAtPick(s, task);
  double closest = 1e9;
  int optimal = 0;
  for (int c = 0; c < 60; ++c) {
    task.update(0.1 * c, s);
    PlanTrajectory plan;
    const PlanCycleStats st = planner.plan(0.1 * c, s, task, f, plan);
    ASSERT_TRUE(planning::endsAtRest(plan, 1e-6));
    optimal += st.source == PlanSource::kOptimal;
    for (int k = 0; k < plan.plan.steps; ++k) {  // the elbow's cube is on the human side
      const SeparatingPlane& pl = planner.planes()[k];
      if (st.source != PlanSource::kOptimal || !pl.valid) continue;
      EXPECT_LE(pl.a.dot(elbow) + r * pl.a.lpNorm<1>(), pl.b + 1e-6) << "cycle " << c;
    }
    s = planning::stateAt(plan, 0.1);
    robot::VertexSet v;
    kin_.computeVertices(s.q, v);
    for (int i = 0; i < v.count; ++i) {
      closest = std::min(closest, (v.position[i] - elbow).norm() - v.radius[i] - r);
    }
  }
  // The elbow sits on the path: the arm stops short of it (then the MPC finds no way past: the
  // other cycles brake or keep the previous plan: 7 of 60 optimal after the QP and trigger
  // branches merged, 23 on the planner's branch alone) and never enters its sphere.
  EXPECT_GT(optimal, 4);
  EXPECT_GT(closest, std::min(bounds_.d_safe, 0.03) - 0.01);
  // The same forecast without the limbs: the arm goes right through where the elbow was.
  MotionPlanner hand_only(kin_, PlannerSettings{});
  hand_only.setBounds(bounds_);
  HandForecast g = f;
  g.limb_points = 0;
  startAtPick(s, task);
  double closest_hand_only = 1e9;
  for (int c = 0; c < 60; ++c) {
    task.update(0.1 * c, s);
    PlanTrajectory plan;
    hand_only.plan(0.1 * c, s, task, g, plan);
    s = planning::stateAt(plan, 0.1);
    robot::VertexSet v;
    kin_.computeVertices(s.q, v);
    for (int i = 0; i < v.count; ++i) {
      closest_hand_only =
          std::min(closest_hand_only, (v.position[i] - elbow).norm() - v.radius[i] - r);
    }
  }
  EXPECT_LT(closest_hand_only, 0.0);
}

TEST_F(MotionPlannerTest, ForecastConflictSeesTheLimbs) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  JointState s;
  TaskReference task;
  startAtPick(s, task);
  const PlanTrajectory rest = brakingTrajectory(s, bounds_.qdd_max, 0.1, 10);
  HandForecast f;
  f.present = true;
  const Eigen::Vector3d ee = kin_.endEffector(s.q);
  for (int k = 0; k <= 10; ++k) {
    f.center[k] = ee + Eigen::Vector3d(1.0, 0.0, 0.5);
    f.radius[k] = 0.06;
    f.limb_center[0][k] = ee + Eigen::Vector3d(0.0, -0.3, 0.0);  // a forearm across the gripper
    f.limb_center[1][k] = ee + Eigen::Vector3d(0.0, 0.3, 0.0);
    f.limb_radius[0][k] = f.limb_radius[1][k] = 0.05;
  }
  EXPECT_FALSE(planner.conflictsWithForecast(rest, f));  // limbs not counted
  f.limb_points = 2;
  EXPECT_TRUE(planner.conflictsWithForecast(rest, f));
}

TEST_F(MotionPlannerTest, CycleAllocatesNothingAfterWarmUp) {
  MotionPlanner planner(kin_, PlannerSettings{});
  planner.setBounds(bounds_);
  HandForecast hand;
  hand.present = true;
  const Eigen::Vector3d mid = pathMiddle();
  JointState s;
  TaskReference task;
  startAtPick(s, task);
  PlanTrajectory plan;
  auto cycle = [&](int c) {
    for (int k = 0; k <= 10; ++k) {
      hand.center[k] = mid + Eigen::Vector3d(0.3 - 0.01 * c, 0.0, 0.1);
      hand.radius[k] = 0.07;
    }
    task.update(0.1 * c, s);
    planner.plan(0.1 * c, s, task, hand, plan);
    s = planning::stateAt(plan, 0.1);
  };
  for (int c = 0; c < 5; ++c) cycle(c);  // warm-up
  test::ScopedAllocationCounter counter;
  for (int c = 5; c < 40; ++c) cycle(c);
  EXPECT_EQ(counter.count().allocations, 0u) << counter.count().bytes << " bytes";
}

}  // namespace
}  // namespace hri::planning
