#include "app/sim_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "app/text_table.hpp"
#include "planning/behaviour.hpp"

namespace hri::app {

void addSimOptions(CLI::App& cli, SimOptions& o) {
  cli.add_option("--behaviour", o.behaviour, "preset B1, B2, B3 or B4 (see hri behaviours)");
  cli.add_option("--vmax", o.vmax, "custom behaviour: maximum EE speed, m/s")
      ->check(hri::cli::inRange(0.0, 2.0));
  cli.add_option("--dmax", o.dmax, "custom behaviour: interaction distance, m")
      ->check(hri::cli::inRange(0.0, 1.0));
  cli.add_option(
         "--scenario", o.scenario,
         "none|reach-across|pass-by|hover|intrusion|replay|replay:FILE|replay-vr:FILE[#TRIAL]")
      ->capture_default_str();
  cli.add_option("--seed", o.seed, "0: the nominal script; otherwise randomised")
      ->capture_default_str();
  cli.add_option("--duration", o.duration, "simulated seconds")
      ->check(hri::cli::inRange(0.5, 3600.0))
      ->capture_default_str();
  cli.add_option("--predictor", o.predictor, "lstm+cv|lstm|cv|ca|zero|reach|reach:<cap m>|<a>+<b>")
      ->capture_default_str();
  cli.add_option("--weights", o.weights, "LSTM weights file (default: the shipped one)");
  cli.add_option("--perception", o.perception,
                 "ideal (true hand + noise) | synthetic (rendered RGB-D frames through the "
                 "perception pipeline)")
      ->capture_default_str();
  cli.add_option("--camera", o.camera,
                 "the hand from a camera through perception instead of the simulated one: "
                 "tum:DIR (a TUM RGB-D recording; its groundtruth_hand.csv is the truth) or "
                 "openni2[:URI] (live)");
  cli.add_option("--calib", o.calib, "calibration of --camera (OpenCV YAML, camera_to_base)");
  cli.add_option("--plant", o.plant,
                 "the arm: ideal (executes each plan exactly) | mujoco (firmware executor + PI "
                 "velocity drives + MuJoCo physics, contacts measured; docs/physics.md)")
      ->check(CLI::IsMember({"ideal", "mujoco"}))
      ->capture_default_str();
  cli.add_option("--executor-rate", o.executor_rate_hz,
                 "--plant mujoco: the executor's control rate, Hz")
      ->check(hri::cli::inRange(50.0, 1000.0))
      ->capture_default_str();
  addDriveFeedforwardOption(cli, o.drive_feedforward);
  cli.add_option("--host-stops-at", o.host_stops_at,
                 "kill the host at this run time, s: no plan is sent from then on (the executor "
                 "plays the last one out; the report gives max_speed_after_last_plan_end_rad_s)")
      ->check(hri::cli::inRange(0.0, 3600.0));
  cli.add_option("--human", o.human,
                 "what the planner avoids: hand (one sphere, the paper) or arm (hand, forearm, "
                 "upper arm; docs/human.md)");
  cli.add_option("--true-arm", o.true_arm,
                 "the person's arm: auto (a human-assembly replay with all 18 columns moves the "
                 "recorded arm, anything else the pose model) | pose-model (always the pose "
                 "model on the hand path; docs/human.md)")
      ->check(CLI::IsMember({"auto", "pose-model"}))
      ->capture_default_str();
  addTriggerOption(cli, o.trigger);
}

void addDriveFeedforwardOption(CLI::App& cli, std::string& feedforward) {
  cli.add_option("--drive-feedforward", feedforward,
                 "--plant mujoco: the drives' acceleration feed-forward: none (PI only), command "
                 "(the drive differentiates its velocity command, times its tuned inertia) or "
                 "model (that acceleration through M(q)); docs/physics.md")
      ->check(CLI::IsMember({"none", "command", "model"}))
      ->capture_default_str();
}

void addTriggerOption(CLI::App& cli, pipeline::PlanTrigger& trigger) {
  cli.add_option_function<std::string>(
         "--trigger", [&trigger](const std::string& s) { pipeline::parsePlanTrigger(s, trigger); },
         "when to plan: tick (every MPC step Δt, the paper; the default) or frame (as soon as "
         "a new camera frame arrives; Δt unchanged, each plan starts at its own time; as safe "
         "as tick in an 800-run campaign, same task time, ~3x the CPU; "
         "docs/benchmarks.md)")
      ->check(CLI::IsMember({"tick", "frame"}))
      ->default_str(pipeline::toString(trigger));
}

bool makeSimConfig(const SimOptions& o, sim::SimConfig& cfg, std::string& error) {
  cfg = sim::defaultSimConfig();
  const bool custom = !std::isnan(o.vmax) || !std::isnan(o.dmax);
  if (custom && !o.behaviour.empty()) {
    error = "give either --behaviour or --vmax/--dmax, not both";
    return false;
  }
  if (custom) {
    if (std::isnan(o.vmax) || std::isnan(o.dmax)) {
      error = "a custom behaviour needs both --vmax and --dmax";
      return false;
    }
    cfg.behaviour = {"custom", "custom", o.vmax, o.dmax};
  } else if (!o.behaviour.empty()) {
    const planning::Behaviour* b = planning::activeBehaviours().find(o.behaviour);
    if (b == nullptr) {
      error = "unknown behaviour '" + o.behaviour + "' (known: B1, B2, B3, B4; or --vmax/--dmax)";
      return false;
    }
    cfg.behaviour = *b;
  }
  if (!planning::validateBehaviour(cfg.behaviour, error)) return false;
  cfg.seed = o.seed;
  cfg.duration_s = o.duration;
  cfg.predictor = o.predictor;
  cfg.weights_path = o.weights;
  cfg.perception = o.perception;
  cfg.camera = o.camera;
  cfg.calib = o.calib;
  cfg.plant = o.plant;
  cfg.executor_rate_hz = o.executor_rate_hz;
  if (!plant::parseDriveFeedforward(o.drive_feedforward, cfg.drive_feedforward)) {
    error = "unknown --drive-feedforward '" + o.drive_feedforward + "' (none, command, model)";
    return false;
  }
  cfg.host_stops_at_s = o.host_stops_at;
  cfg.trigger = o.trigger;
  if (!pipeline::validHumanModel(o.human, error)) return false;
  cfg.human = o.human;
  cfg.recorded_arm = o.true_arm != "pose-model";
  return true;
}

void printSummary(const sim::SimReport& r) {
  auto n = [](int v) { return std::to_string(v); };
  const std::string ms = " / ";
  // Label and value; the label column is as wide as the longest label.
  const std::vector<std::pair<std::string, std::string>> rows{
      {"behaviour", r.behaviour},
      {"v_max (m/s) / d_max (m) / d_safe (m)", fixed(r.vmax, kDecimalsBehaviour) + ms +
                                                   fixed(r.dmax, kDecimalsBehaviour) + ms +
                                                   fixed(r.d_safe, kDecimalsMetres)},
      {"min distance (m)", fixed(r.min_distance_m, kDecimalsMetres)},
      {"collisions while moving",
       n(r.collisions_while_moving) + " (contacts at rest: " + n(r.contacts_at_rest) + ")"},
      {"joint limit violations", n(r.joint_limit_violations)},
      {"plans not ending at rest", n(r.plans_not_at_rest) + " of " + n(r.plans)},
      {"moves completed",
       n(r.tasks_completed) + " (mean " + fixed(r.task_time_s, 2) + " s per move)"},
      {"EE speed task / free run / avoiding (m/s)",
       fixed(r.nominal_ee_speed_mps, kDecimalsSpeed) + ms +
           fixed(r.free_run_ee_speed_mps, kDecimalsSpeed) + ms +
           fixed(r.peak_ee_speed_during_avoidance_mps, kDecimalsSpeed)},
      {"first deviation at distance (m)",
       fixed(r.first_deviation_distance_m.value_or(NAN), kDecimalsMetres)},
      {"infeasible steps",
       n(r.infeasible_steps) + " (avoidance cycles " + n(r.avoidance_cycles) + ")"},
      {"camera frames: hand detected", n(r.frames_detected) + " of " + n(r.frames)},
      {"planner avoids", r.human},
      {"MPC cycle median / p99 / max (ms)", fixed(r.mpc_median_ms, kDecimalsMs) + ms +
                                                fixed(r.mpc_p99_ms, kDecimalsMs) + ms +
                                                fixed(r.mpc_max_ms, kDecimalsMs) + ", " +
                                                fixed(r.mpc_iterations_mean, 2) + " iterations"}};
  std::vector<std::pair<std::string, std::string>> plant_rows;
  if (r.plant_figures) {
    const plant::PlantFigures& f = *r.plant_figures;
    plant_rows = {
        {"plant", r.plant + " (" + std::to_string(f.physics_steps) + " physics steps)"},
        {"contacts (while moving / human-initiated) / ISO/TS 15066 violations",
         std::to_string(f.contacts.size()) + " (" + n(f.contacts_while_moving) + " / " +
             n(f.contacts_at_rest) + ")" + ms + n(r.iso_ts_15066_violations)},
        {"max contact force (N): all / while moving",
         fixed(f.max_contact_force_n, 1) + ms + fixed(f.max_contact_force_while_moving_n, 1)},
        {"joint-limit violations pushed by the person", n(r.joint_limit_violations_pushed)},
        {"max tracking error (rad) / torque-saturated steps",
         fixed(f.max_tracking_error_rad, 4) + ms + std::to_string(f.torque_saturated_steps)},
        {"plans rejected by the executor", n(f.plans_rejected)},
        {"wall time loop / in the plant (s); real-time factor",
         fixed(r.wall_time_s, 2) + ms + fixed(r.arm_wall_time_s, 2) + "; " +
             fixed(r.wall_time_s > 0 ? r.duration_s / r.wall_time_s : NAN, 1) + "x"}};
  }
  std::vector<std::pair<std::string, std::string>> all = rows;
  all.insert(all.end(), plant_rows.begin(), plant_rows.end());
  if (r.has_arm) {  // the true arm, per part
    for (int p = 0; p < human::kArmParts; ++p) {
      const pipeline::PartFigures& f = r.parts[static_cast<std::size_t>(p)];
      all.push_back({std::string("arm: ") + human::toString(static_cast<human::ArmPart>(p)) +
                         " min clearance (m) / contacts moving / at rest",
                     fixed(f.min_clearance_m, kDecimalsMetres) + ms + n(f.collisions_while_moving) +
                         ms + n(f.contacts_at_rest)});
    }
    all.push_back({"arm: samples beyond reach", n(r.arm_samples_out_of_reach)});
    all.push_back({"arm: source / frames with implausible segments",
                   r.human_arm_source + ms + std::to_string(r.arm_segment_gated_frames)});
  }
  std::size_t width = 0;
  for (const auto& row : all) width = std::max(width, row.first.size());
  std::printf("\n");
  for (const auto& [label, value] : all) {
    std::printf("%-*s  %s\n", static_cast<int>(width), label.c_str(), value.c_str());
  }
}

}  // namespace hri::app
