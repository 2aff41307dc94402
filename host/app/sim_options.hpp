#pragma once
// Flags shared by `hri sim` and `hri experiment1`, and the summary table they print.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/range_validator.hpp"

#include "sim/closed_loop_sim.hpp"

namespace hri::app {

struct SimOptions {
  std::string behaviour;  // B1..B4
  double vmax = NAN, dmax = NAN;
  std::string scenario = "reach-across";
  unsigned seed = 0;
  double duration = 20.0;
  std::string predictor = sim::kDefaultPredictor;  // lstm+cv (docs/results.md)
  std::string weights;
  std::string perception = "ideal";
  std::string camera, calib;    // a recording or live camera instead of the simulated one
  std::string plant = "ideal";  // the arm port: ideal | mujoco
  double executor_rate_hz = 250;
  std::string drive_feedforward = "model";  // --plant mujoco: none | command | model
  double host_stops_at = -1;                // s; < 0: the host runs to the end
  pipeline::PlanTrigger trigger = pipeline::defaultPipelineConfig().trigger;
  std::string human = "hand";     // what the planner avoids: hand (the paper) | arm
  std::string true_arm = "auto";  // the person: auto (recorded if the replay has it) | pose-model
};

// Decimals of each kind of number, the same in the summary and in the Experiment 1 table.
inline constexpr int kDecimalsBehaviour = 2;  // v_max (m/s), d_max (m)
inline constexpr int kDecimalsMetres = 3;     // distances, d_safe
inline constexpr int kDecimalsSpeed = 3;      // m/s
inline constexpr int kDecimalsRatio = 2;
inline constexpr int kDecimalsMs = 2;

void addSimOptions(CLI::App& cli, SimOptions& o);
// --drive-feedforward none|command|model (hri sim, hri experiment1, hri campaign).
void addDriveFeedforwardOption(CLI::App& cli, std::string& feedforward);
// --trigger tick|frame (hri sim, hri run, hri experiment1, hri campaign, hri sweep).
void addTriggerOption(CLI::App& cli, pipeline::PlanTrigger& trigger);
// Resolves behaviour / custom (v_max, d_max) and the rest into a config; false + error if invalid.
bool makeSimConfig(const SimOptions& o, sim::SimConfig& cfg, std::string& error);
void printSummary(const sim::SimReport& r);

}  // namespace hri::app
