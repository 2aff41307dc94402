#pragma once
// The closed loop of the main job: a simulated human hand, perception as noisy observations, a
// hand predictor, the Algorithm-1 planner, and an arm that executes each plan. Time is simulated:
// the run is deterministic for a seed and faster than real time.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <hri/common/joint_plan.hpp>

#include "hands/hand_scenario.hpp"
#include "pipeline/pipeline_config.hpp"
#include "pipeline/safety_metrics.hpp"
#include "planning/joint_trajectory.hpp"
#include "plant/contact_event.hpp"
#include "plant/drive_velocity_loop.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::sim {

// The names hri sim, hri campaign and hri experiment1 use (the pipeline and hands modules own
// them).
using hands::kExperiment1Scenario;
using pipeline::kDefaultPredictor;
inline constexpr const char* kExperiment1Predictor = kDefaultPredictor;

// The planning pipeline's configuration (behaviour, planner, task, predictor, camera rate, hand
// radius) and what only the simulator has: its clock, the simulated camera, the log.
struct SimConfig : pipeline::PipelineConfig {
  double duration_s = 20.0;
  // The person of a human-assembly replay with every keypoint: the recorded arm (true) or the
  // pose model on its hand path (false; sim::TrueArm).
  bool recorded_arm = true;
  double substep_s = 0.01;  // metrics and logging resolution
  // The camera runs this long before the arm's first plan (as on a real cell, where perception
  // is up before motion starts): a hand already in the scene at t = 0 has a history to forecast
  // from, instead of being "anywhere" for the first cycles.
  double camera_warmup_s = 1.0;
  double observation_noise_m = 0.003;
  // "ideal": the true hand centre + Gaussian noise; "synthetic": every camera frame is rendered
  // (RGB-D, L515-like noise, marker on the hand) and goes through the perception pipeline.
  std::string perception = "ideal";
  // Instead of the simulated camera: "tum:DIR" (a recording through perception, its ground truth
  // as the hand) or "openni2[:URI]"; calib: the camera's calibration (hands/hand_input.hpp).
  std::string camera, calib;
  unsigned seed = 0;
  bool collect_log = false;
  std::string dump_qp_dir;  // write every MPC QP here (QP file format)
  // The arm port the plans go to: "ideal" (each plan executed exactly) or "mujoco" (the
  // firmware executor + PI velocity drives + MuJoCo physics, host/plant/).
  std::string plant = "ideal";
  double plant_physics_dt_s = 0.001;
  double executor_rate_hz = 250;
  // The drives' acceleration feed-forward (plant::DriveFeedforward, docs/physics.md "Drives").
  plant::DriveFeedforward drive_feedforward = plant::DriveFeedforward::kModel;
  // The host is killed at this run time (< 0: never): no plan is sent from then on.
  double host_stops_at_s = -1;
  // Physics plant only: pictures of the run (a folder of PNGs, or FILE.avi) and the scene as an
  // MJCF file for mujoco-simulate (docs/physics.md).
  std::string video_path, scene_path;
};
inline bool isPlantName(const std::string& s) {
  return s == "ideal" || s == "mujoco";
}

// Built-in defaults: pipeline::defaultPipelineConfig() and the simulator's own.
SimConfig defaultSimConfig();

// Peak end-effector speed of the task reference (its first segment), m/s.
double referenceEeSpeed(const robot::RobotKinematics& kin, const planning::TaskConfig& task);

struct LogRow {
  double t;
  planning::JointVector q, qd;
  Eigen::Vector3d ee;
  double ee_speed;
  bool hand_present;
  Eigen::Vector3d hand;
  double clearance;  // m, libccd true clearance (NaN without hand)
  double d_safe;
  bool avoiding;
};

struct SimReport {
  std::string behaviour, scenario, predictor;
  std::size_t replay_gated_samples = 0;  // recorded samples replaced by the replay's speed gate
  double vmax = 0, dmax = 0, d_safe = 0;
  unsigned seed = 0;
  double duration_s = 0;
  double min_distance_m = 0;        // +inf without hand
  int collisions_while_moving = 0;  // substeps in contact while some joint moves > 1e-3 rad/s
  int contacts_at_rest = 0;
  int joint_limit_violations = 0;  // of the robot's own motion
  // Physics plant: samples outside the limits while a person pushed the arm at rest (not above).
  int joint_limit_violations_pushed = 0;
  int plans = 0, plans_not_at_rest = 0;
  int tasks_completed = 0;
  double task_time_s = 0;  // mean time per completed move
  // Experiment 1's speeds. Nominal: peak EE speed of the task reference itself (one pick -> place
  // segment), the same for every behaviour (docs/behaviours.md). Free run: peak EE speed of this
  // behaviour without a hand (what its bounds let it make of the reference).
  double nominal_ee_speed_mps = 0;
  double free_run_ee_speed_mps = 0;
  double peak_ee_speed_during_avoidance_mps = 0;
  std::optional<double> first_deviation_distance_m;  // hand distance when the path first deviates
  int infeasible_steps = 0;  // cycles whose plan is not a fresh optimal MPC solution
  // Of those: the hand within the margin of a part no joint moves (the MPC is not solved), and
  // solver verdicts `infeasible`, with how many of them carry a certificate that checks.
  int fixed_part_stops = 0, mpc_infeasible = 0, mpc_infeasible_certified = 0;
  int avoidance_cycles = 0;
  int frames = 0, frames_detected = 0;  // camera frames with the hand in the scene / detected
  double mpc_median_ms = 0, mpc_p99_ms = 0, mpc_max_ms = 0, mpc_iterations_mean = 0;
  double qp_iterations_mean = 0;
  double wall_time_s = 0, arm_wall_time_s = 0;  // the closed loop, and inside the arm port
  std::string plant = "ideal";
  std::string drive_feedforward = "model";  // the physics plant's drives (PlantConfig)
  // Measured by a physics plant only (absent for the ideal arm, which has no contact physics).
  std::optional<plant::PlantFigures> plant_figures;
  int iso_ts_15066_violations = 0;           // contacts over the body region's force limit
  double last_plan_end_s = 0;                // run time at which the last plan sent ends
  double max_speed_after_last_plan_end = 0;  // rad/s, measured, max over joints, from then on
  // Last time after that end at which some joint still moved >= 0.01 rad/s (0: at rest from it).
  double settle_after_last_plan_end_s = 0;
  // The true arm (sim::TrueArm: the recorded arm of a full human-assembly replay, else the pose
  // model on the hand's path, shoulder per placeShoulder), measured in every run whatever the
  // planner avoids; index = human::ArmPart.
  std::string human = "hand";  // what the planner avoided
  bool has_arm = false;
  bool shoulder_walks = false;
  std::string human_arm_source;              // "recorded", "pose-model" ("" without a true arm)
  std::size_t arm_segment_gated_frames = 0;  // recorded arm: frames with implausible segments
  std::array<pipeline::PartFigures, human::kArmParts> parts{};
  int arm_samples = 0, arm_samples_out_of_reach = 0;
  std::vector<LogRow> log;
  std::string error;        // non-empty: the run could not start (bad scenario, predictor, ...)
  int video_frames = 0;     // SimConfig::video_path: pictures written
  std::string video_error;  // why the pictures stopped early ("" if they did not)
};

// Runs the closed loop. `nominal_ee` (EE positions per substep of the same behaviour without a
// hand) enables first_deviation_distance; runNominal() makes it.
SimReport runSimulation(const SimConfig& config, const std::string& scenario,
                        const std::vector<Eigen::Vector3d>* nominal_ee = nullptr,
                        double free_run_peak_speed = 0.0);
// The reference run without a hand: EE path and peak speed for the report's comparisons.
struct NominalRun {
  std::vector<Eigen::Vector3d> ee;
  double peak_speed = 0;
};
NominalRun runNominal(const SimConfig& config);
// Nominal + scenario run, comparisons filled in.
SimReport runWithNominal(const SimConfig& config, const std::string& scenario);

}  // namespace hri::sim
