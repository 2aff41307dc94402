// hri experiment1: the paper's Experiment 1 in simulation. The four behaviours on the same task and
// the same standard scenario; a markdown + JSON table and the velocity-vs-distance figures.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/cli_parse.hpp"
#include "app/sim_options.hpp"
#include "planning/behaviour.hpp"
#include "plot/figure_writer.hpp"
#include "sim/sim_output.hpp"

namespace hri::app {

int runExperiment1(int argc, char** argv) {
  CLI::App cli{"Experiment 1: the four behaviours on the standard scenario", "hri experiment1"};
  std::string out = "out/experiment1";
  SimOptions o;
  o.duration = 12.0;
  o.scenario = sim::kExperiment1Scenario;
  o.predictor = sim::kExperiment1Predictor;
  cli.add_option("--out", out, "output folder")->capture_default_str();
  cli.add_option("--scenario", o.scenario, "scenario (default: the standard one, pass-by)")
      ->capture_default_str();
  cli.add_option("--duration", o.duration, "simulated seconds per behaviour")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  cli.add_option("--predictor", o.predictor, "lstm+cv|lstm|cv|ca|zero|reach|reach:<cap m>|<a>+<b>")
      ->capture_default_str();
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "hri experiment1: error: %s: %s\n", out.c_str(), ec.message().c_str());
    return kExitBadInput;
  }
  nlohmann::json all = nlohmann::json::array();
  std::string md =
      "# Experiment 1 (simulation)\n\nScenario `" + o.scenario + "`, predictor `" + o.predictor +
      "`, " + std::to_string(static_cast<int>(o.duration)) +
      " s per behaviour, same task reference for all.\n\n"
      "| behaviour | v_max (m/s) | d_max (m) | first deviation at (m) | nominal (task) EE speed "
      "(m/s) | free-run EE speed (m/s) | peak EE speed avoiding (m/s) | peak/nominal | "
      "peak/free run | min distance (m) | collisions while moving | moves | infeasible steps | "
      "MPC median / p99 (ms) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool safe = true;
  nlohmann::json figures = nlohmann::json::array();
  std::vector<sim::SimReport> runs;
  for (const char* id : {"B1", "B2", "B3", "B4"}) {
    SimOptions bo = o;
    bo.behaviour = id;
    sim::SimConfig cfg;
    std::string error;
    if (!makeSimConfig(bo, cfg, error)) {
      std::fprintf(stderr, "hri experiment1: error: %s\n", error.c_str());
      return kExitBadInput;
    }
    cfg.collect_log = true;
    std::printf("running %s ...\n", id);
    std::fflush(stdout);
    const sim::SimReport r = sim::runWithNominal(cfg, o.scenario);
    if (!r.error.empty()) {
      std::fprintf(stderr, "hri experiment1: error: %s\n", r.error.c_str());
      return kExitBadInput;
    }
    printSummary(r);
    safe = safe && r.collisions_while_moving == 0 && r.joint_limit_violations == 0 &&
           r.plans_not_at_rest == 0;
    all.push_back(sim::reportJson(r));
    figures.push_back(sim::timePlotFigure(out + "/" + id + "_timeline", r));
    figures.push_back(sim::speedDistanceFigure(out + "/" + id + "_speed_vs_distance", {r},
                                               "EE speed against hand distance (approach)"));
    runs.push_back(r);
    char row[512];
    const double ratio = r.nominal_ee_speed_mps > 0
                             ? r.peak_ee_speed_during_avoidance_mps / r.nominal_ee_speed_mps
                             : NAN;
    const double free_ratio = r.free_run_ee_speed_mps > 0
                                  ? r.peak_ee_speed_during_avoidance_mps / r.free_run_ee_speed_mps
                                  : NAN;
    const std::string dev =
        r.first_deviation_distance_m && std::isfinite(*r.first_deviation_distance_m)
            ? std::to_string(*r.first_deviation_distance_m).substr(0, 5)
            : "-";
    std::snprintf(
        row, sizeof(row),
        "| %s | %.2f | %.2f | %s | %.3f | %.3f | %.3f | %.2f | %.2f | %.3f | %d | %d | %d | %.2f / "
        "%.2f |\n",
        id, r.vmax, r.dmax, dev.c_str(), r.nominal_ee_speed_mps, r.free_run_ee_speed_mps,
        r.peak_ee_speed_during_avoidance_mps, ratio, free_ratio, r.min_distance_m,
        r.collisions_while_moving, r.tasks_completed, r.infeasible_steps, r.mpc_median_ms,
        r.mpc_p99_ms);
    md += row;
  }
  figures.push_back(sim::speedDistanceFigure(
      out + "/experiment1_speed_vs_distance", runs,
      "Experiment 1: EE speed against hand distance while the hand approaches"));
  if (const std::string err = plot::drawFigures(figures); !err.empty()) {
    std::fprintf(stderr, "hri experiment1: error: %s\n", err.c_str());
    return kExitBadInput;
  }
  md +=
      "\nFigures (PNG and SVG): `experiment1_speed_vs_distance` (the four behaviours side by "
      "side), `B*_speed_vs_distance` (EE speed against hand distance while the hand "
      "approaches), `B*_timeline` (EE speed and clearance over time, avoidance shaded).\n";
  std::ofstream(out + "/experiment1.md") << md;
  std::ofstream(out + "/experiment1.json") << all.dump(2) << '\n';
  std::printf("\n%s\nwrote %s/experiment1.md, experiment1.json and 9 figures (PNG + SVG)\n",
              md.c_str(), out.c_str());
  return safe ? kExitOk : kExitFailed;
}

}  // namespace hri::app
