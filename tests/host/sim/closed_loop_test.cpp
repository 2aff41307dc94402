// Passive safety in simulation: randomised scenarios (seeds, start times, hand speeds up to
// 1.5 m/s) for all four behaviours: no collision while moving, no limit violation, every plan ends
// at rest. The long campaign (≥ 1000 runs per behaviour) is `hri campaign`, see docs/results.md.
#include "sim/closed_loop_sim.hpp"
#include "sim/sim_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace hri::sim {
namespace {

#if defined(HRI_SANITIZED)
constexpr int kSeeds = 1;  // sanitizer builds run ~10x slower: the release build runs them all
#else
constexpr int kSeeds = 3;
#endif

class Campaign : public ::testing::TestWithParam<const char*> {};

TEST_P(Campaign, NoCollisionWhileMovingNoLimitViolationEveryPlanAtRest) {
  const std::string behaviour = GetParam();
  int runs = 0, avoidance = 0;
  for (const char* scenario : {"reach-across", "pass-by", "hover", "intrusion", "replay"}) {
    for (int seed = 1; seed <= kSeeds; ++seed) {
      SimConfig cfg = defaultSimConfig();
      cfg.behaviour = *planning::builtinBehaviours().find(behaviour);
      cfg.seed = seed * 101 + runs;
      cfg.duration_s = 8.0;
      const SimReport r = runSimulation(cfg, scenario);
      ASSERT_TRUE(r.error.empty()) << r.error;
      EXPECT_EQ(r.collisions_while_moving, 0)
          << behaviour << " " << scenario << " seed " << cfg.seed;
      EXPECT_EQ(r.joint_limit_violations, 0)
          << behaviour << " " << scenario << " seed " << cfg.seed;
      EXPECT_EQ(r.plans_not_at_rest, 0) << behaviour << " " << scenario;
      EXPECT_EQ(r.plans, 80);
      avoidance += r.avoidance_cycles;
      ++runs;
    }
  }
  EXPECT_GT(avoidance, 0) << "the scenarios must actually make the robot avoid";
}

INSTANTIATE_TEST_SUITE_P(AllBehaviours, Campaign, ::testing::Values("B1", "B2", "B3", "B4"));

TEST(ClosedLoop, WithoutAHandTheTaskProgresses) {
  SimConfig cfg = defaultSimConfig();
  cfg.duration_s = 10.0;
  const SimReport r = runSimulation(cfg, "none");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_GE(r.tasks_completed, 3);
  EXPECT_EQ(r.infeasible_steps, 0);
  EXPECT_FALSE(std::isfinite(r.min_distance_m));  // no hand, no distance
}

// The per-frame trigger: a plan whenever a camera frame (30 Hz) is seen, about three per Δt,
// each from the arm's own state; no collision while moving, every plan ends at rest, and the
// task still progresses with a hand crossing.
TEST(ClosedLoop, PerFrameTriggerPlansAtTheCameraRate) {
  SimConfig cfg = defaultSimConfig();
  cfg.duration_s = 6.0;
  cfg.seed = 3;
  const SimReport tick = runSimulation(cfg, "intrusion");
  cfg.trigger = pipeline::PlanTrigger::kFrame;
  const SimReport frame = runSimulation(cfg, "intrusion");
  ASSERT_TRUE(frame.error.empty()) << frame.error;
  EXPECT_EQ(tick.plans, 60);
  EXPECT_GE(frame.plans, 170);  // 30 Hz frames seen on the 10 ms substep grid
  EXPECT_LE(frame.plans, 181);
  EXPECT_EQ(frame.collisions_while_moving, 0);
  EXPECT_EQ(frame.joint_limit_violations, 0);
  EXPECT_EQ(frame.plans_not_at_rest, 0);
  EXPECT_GE(frame.tasks_completed, 1);
  EXPECT_GT(frame.avoidance_cycles, 0);
}

// The frame campaign's first unsafe run (B1, reach-across, seed 1000): the hand reaches into the
// arm's path at 1.4 s, the arm brakes at every frame and must be at rest before the contact at
// 1.57 s (it crept on at 0.045 rad/s into the hand when each frame restarted the stop).
TEST(ClosedLoop, PerFrameTriggerStopsBeforeTheHandArrives) {
  SimConfig cfg = defaultSimConfig();
  cfg.behaviour = *planning::builtinBehaviours().find("B1");
  cfg.duration_s = 2.5;
  cfg.seed = 1000;
  cfg.trigger = pipeline::PlanTrigger::kFrame;
  const SimReport r = runSimulation(cfg, "reach-across");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_LT(r.min_distance_m, 0.0) << "the hand must reach the arm for this test to mean anything";
  EXPECT_GT(r.contacts_at_rest, 0);
  EXPECT_EQ(r.collisions_while_moving, 0);
  EXPECT_EQ(r.plans_not_at_rest, 0);
}

TEST(ClosedLoop, DeterministicForASeed) {
  SimConfig cfg = defaultSimConfig();
  cfg.duration_s = 4.0;
  cfg.seed = 7;
  const SimReport a = runSimulation(cfg, "intrusion");
  const SimReport b = runSimulation(cfg, "intrusion");
  EXPECT_EQ(a.min_distance_m, b.min_distance_m);
  EXPECT_EQ(a.avoidance_cycles, b.avoidance_cycles);
}

TEST(ClosedLoop, Experiment1ClaimsHoldOnTheStandardScenario) {
  // The paper's Experiment 1 on the standard scenario: (1) the first deviation from the nominal
  // path happens farther from the hand for the long interaction distance; (2) while avoiding, the
  // high-v_max behaviours speed up beyond the task's nominal EE speed and the low ones stay below.
  std::map<std::string, SimReport> r;
  for (const char* id : {"B1", "B2", "B3", "B4"}) {
    SimConfig cfg = defaultSimConfig();
    cfg.behaviour = *planning::builtinBehaviours().find(id);
    cfg.duration_s = 6.0;
    cfg.predictor = kExperiment1Predictor;
    r[id] = runWithNominal(cfg, kExperiment1Scenario);
    ASSERT_TRUE(r[id].error.empty()) << r[id].error;
    ASSERT_TRUE(r[id].first_deviation_distance_m.has_value()) << id;
    EXPECT_EQ(r[id].collisions_while_moving, 0) << id;
    EXPECT_GT(r[id].avoidance_cycles, 0) << id;
  }
  EXPECT_GT(*r["B2"].first_deviation_distance_m, *r["B1"].first_deviation_distance_m);
  EXPECT_GT(*r["B4"].first_deviation_distance_m, *r["B3"].first_deviation_distance_m);
  auto ratio = [&](const char* id) {
    return r[id].peak_ee_speed_during_avoidance_mps / r[id].nominal_ee_speed_mps;
  };
  EXPECT_LT(ratio("B1"), 1.0);
  EXPECT_LT(ratio("B2"), 1.0);
  EXPECT_GT(ratio("B3"), 1.0);
  EXPECT_GT(ratio("B4"), 1.0);
  // And no behaviour exceeds its own v_max (2% linearisation allowance).
  for (const auto& [id, rep] : r)
    EXPECT_LE(rep.peak_ee_speed_during_avoidance_mps, 1.02 * rep.vmax);
}

// The true arm is measured in every run; with --human arm the planner also observes its elbow and
// shoulder, and avoids the limbs: its plans differ from the hand-only planner's, and no part of
// the true arm is hit while moving on the standard scenario.
TEST(ClosedLoop, HumanArmObservesTheElbowAndShoulderAndMeasuresEveryPart) {
  SimConfig cfg = defaultSimConfig();
  cfg.duration_s = 6.0;
  cfg.seed = 3;
  const SimReport hand = runSimulation(cfg, kExperiment1Scenario);
  cfg.human = "arm";
  const SimReport arm = runSimulation(cfg, kExperiment1Scenario);
  ASSERT_TRUE(hand.error.empty() && arm.error.empty()) << hand.error << arm.error;
  EXPECT_EQ(hand.human, "hand");
  EXPECT_EQ(arm.human, "arm");
  for (const SimReport* r : {&hand, &arm}) {
    ASSERT_TRUE(r->has_arm);
    EXPECT_GT(r->arm_samples, 0);
    EXPECT_TRUE(
        std::isfinite(r->parts[static_cast<int>(human::ArmPart::kForearm)].min_clearance_m));
  }
  EXPECT_NE(arm.avoidance_cycles, hand.avoidance_cycles);  // the limbs are in the obstacle
  for (const pipeline::PartFigures& p : arm.parts) EXPECT_EQ(p.collisions_while_moving, 0);
}

TEST(ClosedLoop, AFullHumanAssemblyReplayMovesTheRecordedArm) {
  // 18 columns (tests/data/human-assembly-arm): the true arm is the recording's; the repo's
  // 6-column copy keeps the pose model.
  SimConfig cfg = defaultSimConfig();
  cfg.duration_s = 3.5;
  cfg.seed = 1;
  cfg.human = "arm";
  const SimReport rec =
      runSimulation(cfg, "replay:" HRI_SOURCE_DIR
                         "/tests/data/human-assembly-arm/task1_human2_trial1_lines801-860.txt");
  const SimReport pose = runSimulation(cfg, "replay");
  ASSERT_TRUE(rec.error.empty() && pose.error.empty()) << rec.error << pose.error;
  EXPECT_EQ(rec.human_arm_source, "recorded");
  EXPECT_EQ(pose.human_arm_source, "pose-model");
  ASSERT_TRUE(rec.has_arm);
  EXPECT_GT(rec.arm_samples, 0);
  EXPECT_EQ(rec.arm_samples_out_of_reach, 0);  // a recorded arm is where it is
  EXPECT_EQ(rec.arm_segment_gated_frames, 0u);
  for (const pipeline::PartFigures& p : rec.parts) EXPECT_TRUE(std::isfinite(p.min_clearance_m));
  EXPECT_EQ(reportJson(rec)["human_arm_source"], "recorded");
  EXPECT_EQ(reportJson(pose)["human_arm_source"], "pose-model");
}

TEST(ClosedLoop, BadInputIsReportedNotRun) {
  SimConfig cfg = defaultSimConfig();
  EXPECT_NE(runSimulation(cfg, "no-such-scenario").error.find("unknown scenario"),
            std::string::npos);
  EXPECT_NE(runSimulation(cfg, "replay:/nonexistent.txt").error.find("cannot open"),
            std::string::npos);
  cfg.predictor = "oracle";
  EXPECT_FALSE(runSimulation(cfg, "none").error.empty());
  cfg = defaultSimConfig();
  cfg.behaviour.v_max = std::nan("");
  EXPECT_NE(runSimulation(cfg, "none").error.find("v_max"), std::string::npos);
}

}  // namespace
}  // namespace hri::sim
