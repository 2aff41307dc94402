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
#include "app/text_table.hpp"
#include "cli/output_paths.hpp"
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
      ->check(hri::cli::inRange(1.0, 600.0))
      ->capture_default_str();
  cli.add_option("--predictor", o.predictor, "lstm+cv|lstm|cv|ca|zero|reach|reach:<cap m>|<a>+<b>")
      ->capture_default_str();
  cli.add_option("--plant", o.plant, "the arm: ideal | mujoco (docs/physics.md)")
      ->check(CLI::IsMember({"ideal", "mujoco"}))
      ->capture_default_str();
  cli.add_option("--human", o.human,
                 "what the planner avoids: hand (the paper) or arm (hand, forearm, upper arm)")
      ->check(CLI::IsMember({"hand", "arm"}))
      ->capture_default_str();
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (badOutputPath("hri experiment1", {checkOutputFolder("--out", out)})) return kExitBadInput;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "hri experiment1: error: %s: %s\n", out.c_str(), ec.message().c_str());
    return kExitBadInput;
  }
  nlohmann::json all = nlohmann::json::array();
  std::string md =
      "# Experiment 1 (simulation)\n\nScenario `" + o.scenario + "`, predictor `" + o.predictor +
      "`, " + fixed(o.duration, 0) + " s per behaviour, same task reference for all" +
      (o.plant == "ideal" ? std::string() : ", plant `" + o.plant + "` (docs/physics.md)") +
      ".\n\n";
  // The physics plant's own figures per behaviour (none for the ideal arm).
  TextTable plant_table({{"behaviour", "", ""},
                         {"contacts", "", ""},
                         {"contacts while moving", "", "moving"},
                         {"ISO/TS 15066 violations", "", "ISO viol."},
                         {"max contact force", "N", "max F"},
                         {"max tracking error", "rad", "track err"},
                         {"torque-saturated steps", "", "tau sat"},
                         {"plans rejected by the executor", "", "rejected"}});
  // Each number is rounded once, here; the summary above each row uses the same decimals.
  TextTable table({{"behaviour", "", ""},
                   {"v_max", "m/s", ""},
                   {"d_max", "m", ""},
                   {"first deviation at", "m", "1st dev."},
                   {"nominal (task) EE speed", "m/s", "EE task"},
                   {"free-run EE speed", "m/s", "EE free"},
                   {"peak EE speed avoiding", "m/s", "EE avoid"},
                   {"peak/nominal", "", "/task"},
                   {"peak/free run", "", "/free"},
                   {"min distance", "m", "min dist"},
                   {"collisions while moving", "", "collisions"},
                   {"moves", "", ""},
                   {"infeasible steps", "", "infeasible"},
                   {"MPC median / p99", "ms", "MPC med/p99"}});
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
    std::printf("running %s ... ", id);
    std::fflush(stdout);
    const sim::SimReport r = sim::runWithNominal(cfg, o.scenario);
    if (!r.error.empty()) {
      std::fprintf(stderr, "hri experiment1: error: %s\n", r.error.c_str());
      return kExitBadInput;
    }
    // One line per behaviour (hri sim prints the full summary); the rest is in the table below.
    std::printf(
        "joint limit violations %d, plans not ending at rest %d of %d, contacts at rest %d\n",
        r.joint_limit_violations, r.plans_not_at_rest, r.plans, r.contacts_at_rest);
    safe = safe && r.collisions_while_moving == 0 && r.joint_limit_violations == 0 &&
           r.plans_not_at_rest == 0;
    all.push_back(sim::reportJson(r));
    figures.push_back(sim::timePlotFigure(out + "/" + id + "_timeline", r));
    figures.push_back(sim::speedDistanceFigure(out + "/" + id + "_speed_vs_distance", {r},
                                               "EE speed against hand distance (approach)"));
    runs.push_back(r);
    if (r.plant_figures) {
      const plant::PlantFigures& f = *r.plant_figures;
      safe = safe && f.contacts_while_moving == 0 && r.iso_ts_15066_violations == 0;
      plant_table.addRow(
          {id, std::to_string(f.contacts.size()), std::to_string(f.contacts_while_moving),
           std::to_string(r.iso_ts_15066_violations), fixed(f.max_contact_force_n, 1),
           fixed(f.max_tracking_error_rad, 4), std::to_string(f.torque_saturated_steps),
           std::to_string(f.plans_rejected)});
    }
    const double ratio = r.nominal_ee_speed_mps > 0
                             ? r.peak_ee_speed_during_avoidance_mps / r.nominal_ee_speed_mps
                             : NAN;
    const double free_ratio = r.free_run_ee_speed_mps > 0
                                  ? r.peak_ee_speed_during_avoidance_mps / r.free_run_ee_speed_mps
                                  : NAN;
    table.addRow({id, fixed(r.vmax, kDecimalsBehaviour), fixed(r.dmax, kDecimalsBehaviour),
                  fixed(r.first_deviation_distance_m.value_or(NAN), kDecimalsMetres),
                  fixed(r.nominal_ee_speed_mps, kDecimalsSpeed),
                  fixed(r.free_run_ee_speed_mps, kDecimalsSpeed),
                  fixed(r.peak_ee_speed_during_avoidance_mps, kDecimalsSpeed),
                  fixed(ratio, kDecimalsRatio), fixed(free_ratio, kDecimalsRatio),
                  fixed(r.min_distance_m, kDecimalsMetres),
                  std::to_string(r.collisions_while_moving), std::to_string(r.tasks_completed),
                  std::to_string(r.infeasible_steps),
                  fixed(r.mpc_median_ms, kDecimalsMs) + " / " + fixed(r.mpc_p99_ms, kDecimalsMs)});
  }
  md += table.markdown();
  if (o.plant != "ideal") md += "\nPlant `" + o.plant + "`:\n\n" + plant_table.markdown();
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
  std::printf(
      "\nExperiment 1: scenario %s, predictor %s, %s s per behaviour\n\n%s\nwrote "
      "%s/experiment1.md, experiment1.json and 9 figures (PNG + SVG)\n",
      o.scenario.c_str(), o.predictor.c_str(), fixed(o.duration, 0).c_str(),
      (table.aligned() + (o.plant == "ideal" ? "" : "\n" + plant_table.aligned())).c_str(),
      out.c_str());
  return safe ? kExitOk : kExitFailed;
}

}  // namespace hri::app
