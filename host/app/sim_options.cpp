#include "app/sim_options.hpp"

#include <cmath>
#include <cstdio>

#include "planning/behaviour.hpp"

namespace hri::app {

void addSimOptions(CLI::App& cli, SimOptions& o) {
  cli.add_option("--behaviour", o.behaviour, "preset B1, B2, B3 or B4 (see hri behaviours)");
  cli.add_option("--vmax", o.vmax, "custom behaviour: maximum EE speed, m/s");
  cli.add_option("--dmax", o.dmax, "custom behaviour: interaction distance, m");
  cli.add_option("--scenario", o.scenario,
                 "none|reach-across|pass-by|hover|intrusion|replay|replay:FILE")
      ->capture_default_str();
  cli.add_option("--seed", o.seed, "0: the nominal script; otherwise randomised")
      ->capture_default_str();
  cli.add_option("--duration", o.duration, "simulated seconds")
      ->check(CLI::Range(0.5, 3600.0))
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
    const planning::Behaviour* b = planning::builtinBehaviours().find(o.behaviour);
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
  return true;
}

void printSummary(const sim::SimReport& r) {
  auto opt = [](const std::optional<double>& v) {
    char buf[32];
    if (!v || !std::isfinite(*v)) return std::string("-");
    std::snprintf(buf, sizeof(buf), "%.3f", *v);
    return std::string(buf);
  };
  std::printf("\n%-38s %s\n", "behaviour", r.behaviour.c_str());
  std::printf("%-38s %.3f / %.3f / %.3f\n", "v_max (m/s) / d_max (m) / d_safe (m)", r.vmax, r.dmax,
              r.d_safe);
  std::printf("%-38s %.3f\n", "min distance (m)", r.min_distance_m);
  std::printf("%-38s %d (contacts at rest: %d)\n", "collisions while moving",
              r.collisions_while_moving, r.contacts_at_rest);
  std::printf("%-38s %d\n", "joint limit violations", r.joint_limit_violations);
  std::printf("%-38s %d of %d\n", "plans not ending at rest", r.plans_not_at_rest, r.plans);
  std::printf("%-38s %d (mean %.2f s per move)\n", "moves completed", r.tasks_completed,
              r.task_time_s);
  std::printf("%-38s %.3f / %.3f / %.3f\n", "EE speed task / free run / avoiding (m/s)",
              r.nominal_ee_speed_mps, r.free_run_ee_speed_mps,
              r.peak_ee_speed_during_avoidance_mps);
  std::printf("%-38s %s\n", "first deviation at distance (m)",
              opt(r.first_deviation_distance_m).c_str());
  std::printf("%-38s %d (avoidance cycles %d)\n", "infeasible steps", r.infeasible_steps,
              r.avoidance_cycles);
  std::printf("%-38s %d of %d\n", "camera frames: hand detected", r.frames_detected, r.frames);
  std::printf("%-38s %.3f / %.3f / %.3f ms, %.2f iterations\n", "MPC cycle median / p99 / max",
              r.mpc_median_ms, r.mpc_p99_ms, r.mpc_max_ms, r.mpc_iterations_mean);
}

}  // namespace hri::app
