#pragma once
// A campaign is a set of run groups (a behaviour preset, or one (v_max, d_max) cell of a sweep),
// each with the same R randomised closed-loop runs: run i has seed 1000 + i and cycles through
// the scenarios, so every group sees the same hands (paired comparison). The runs are numbered
// group-major (global index g * R + i); shard K of N runs the global indices with
// index % N == K - 1, so any sharding runs every run exactly once and its records are the same.
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "human/body_geometry.hpp"
#include "planning/behaviour.hpp"
#include "sim/closed_loop_sim.hpp"

namespace hri::campaign {

struct CampaignSpec {
  std::string kind = "campaign";  // "campaign" (presets) or "sweep" (grid of cells)
  std::vector<planning::Behaviour> groups;
  int runs_per_group = 1000;
  double duration_s = 8.0;
  std::string predictor = sim::kDefaultPredictor;
  std::string weights;  // "" = shipped
  pipeline::PlanTrigger trigger = pipeline::defaultPipelineConfig().trigger;
  std::vector<std::string> scenarios = {"reach-across", "pass-by", "hover", "intrusion", "replay"};
  std::string plant = "ideal";  // the arm port of every run (sim::SimConfig::plant)
  std::string human = "hand";   // what the planner avoids: hand (the paper) | arm (docs/human.md)
  std::string drive_feedforward = "model";  // physics plant's drives (plant::DriveFeedforward)
  // Sweep only: the grid as given on the command line (lo, hi, steps per axis).
  std::vector<double> vmax_axis, dmax_axis;
};

nlohmann::json specJson(const CampaignSpec& spec);
bool specFromJson(const nlohmann::json& j, CampaignSpec& spec, std::string& error);

struct Shard {
  int k = 1, n = 1;  // shard k of n, 1 <= k <= n
};
// "K/N" with 1 <= K <= N <= 100000.
bool parseShard(const std::string& text, Shard& shard, std::string& error);

// What one run contributes to its group's summary. Everything but the timing fields is a
// deterministic function of (group, run).
struct RunRecord {
  int group = 0, run = 0;
  unsigned seed = 0;
  std::string scenario;
  int collision_substeps_while_moving = 0, contact_substeps_at_rest = 0;
  int joint_limit_violations = 0, plans = 0, plans_not_at_rest = 0, infeasible_steps = 0;
  int fixed_part_stops = 0, mpc_infeasible = 0, mpc_infeasible_certified = 0;
  int moves = 0;
  double task_time_per_move_s = 0;        // mean over this run's moves
  double min_clearance_m = 0;             // +inf: the hand never came into the scene
  double first_deviation_m = -1;          // < 0: the path never deviated
  double peak_over_nominal_speed = -1;    // < 0: no avoidance in this run
  double mpc_p99_ms = 0, mpc_max_ms = 0;  // wall time: not part of the comparable report
  // A physics plant's measurements (zero for the ideal arm).
  int contacts = 0, contacts_while_moving = 0, iso_ts_15066_violations = 0;
  int human_initiated_contacts = 0, joint_limit_violations_pushed = 0;
  int contacts_while_plan_moving = 0;
  double max_contact_force_n = 0, max_contact_force_while_moving_n = 0, max_tracking_error_rad = 0;
  long torque_saturated_steps = 0;
  // The true arm per part (human::ArmPart order: hand, forearm, upper arm, shoulder).
  bool has_arm = false;
  std::array<int, human::kArmParts> part_collision_substeps_while_moving{};
  std::array<double, human::kArmParts> part_min_clearance_m{};
  bool unsafe() const {
    return collision_substeps_while_moving > 0 || joint_limit_violations > 0 ||
           plans_not_at_rest > 0 || contacts_while_moving > 0 || iso_ts_15066_violations > 0;
  }
};

RunRecord recordFromReport(const sim::SimReport& r, int group, int run);
nlohmann::json recordJson(const RunRecord& rec);
bool recordFromJson(const nlohmann::json& j, RunRecord& rec, std::string& error);

// Runs this shard's runs on `threads` workers; records in global-index order. On a run that
// cannot start (bad predictor, weights, scenario) returns false with the error.
bool runShard(const CampaignSpec& spec, const Shard& shard, int threads,
              std::vector<RunRecord>& records, std::string& error);

}  // namespace hri::campaign
