#pragma once
// Flags shared by `hri sim` and `hri experiment1`, and the summary table they print.
#include <string>

#include <CLI/CLI.hpp>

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
  std::string camera, calib;  // a recording or live camera instead of the simulated one
};

void addSimOptions(CLI::App& cli, SimOptions& o);
// Resolves behaviour / custom (v_max, d_max) and the rest into a config; false + error if invalid.
bool makeSimConfig(const SimOptions& o, sim::SimConfig& cfg, std::string& error);
void printSummary(const sim::SimReport& r);

}  // namespace hri::app
