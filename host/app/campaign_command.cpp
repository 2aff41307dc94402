// hri campaign: the long passive-safety campaign. For every behaviour, RUNS randomised runs cycling
// through the scenarios (random start times, offsets, hand speeds up to --max-hand-speed), and a
// table of collisions while moving, limit violations and plans not at rest.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli_parse.hpp"
#include "hri/cli/output_paths.hpp"
#include "planning/behaviour.hpp"
#include "sim/closed_loop_sim.hpp"

namespace hri::app {

int runCampaign(int argc, char** argv) {
  CLI::App cli{"Randomised passive-safety campaign over all behaviours", "hri campaign"};
  int runs = 1000;
  double duration = 8.0;
  int threads = 2;
  std::string predictor = sim::kDefaultPredictor, report, weights;
  std::vector<std::string> scenarios = {"reach-across", "pass-by", "hover", "intrusion", "replay"};
  cli.add_option("--runs", runs, "runs per behaviour")
      ->check(hri::cli::inRange(1, 1000000))
      ->capture_default_str();
  cli.add_option("--duration", duration, "simulated seconds per run")
      ->check(hri::cli::inRange(1.0, 600.0))
      ->capture_default_str();
  cli.add_option("--threads", threads, "worker threads")
      ->check(hri::cli::inRange(1, 64))
      ->capture_default_str();
  cli.add_option("--predictor", predictor, "lstm+cv|lstm|cv|ca|zero|reach|reach:<cap m>|<a>+<b>")
      ->capture_default_str();
  cli.add_option("--scenarios", scenarios, "scenarios to cycle through");
  cli.add_option("--weights", weights,
                 "LSTM weights / inflation radii file (default: the shipped weights)");
  cli.add_option("--report", report, "write the table as JSON here");
  std::vector<std::string> only;
  cli.add_option("--behaviours", only, "run only these presets (default: all)");
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (badOutputPath("hri campaign", {checkOutputFile("--report", report)})) return kExitBadInput;

  nlohmann::json out = nlohmann::json::object();
  bool all_safe = true;
  std::printf("%-4s %6s %10s %10s %10s %10s %12s %10s %8s %10s\n", "beh", "runs", "collide_mv",
              "runs_coll", "limit_viol", "not_rest", "min_dist_m", "infeas_%", "moves",
              "med_min_m");
  for (const std::string& id : only) {
    if (planning::activeBehaviours().find(id) == nullptr) {
      std::fprintf(stderr, "hri campaign: error: --behaviours: unknown preset '%s'\n", id.c_str());
      return kExitBadInput;
    }
  }
  for (const planning::Behaviour& b : planning::activeBehaviours().presets) {
    if (!only.empty() && std::find(only.begin(), only.end(), b.id) == only.end()) continue;
    std::atomic<int> next{0};
    // Every unsafe run, so that it can be replayed with `hri sim --seed S --scenario X`.
    std::vector<std::pair<unsigned, std::string>> unsafe_runs;
    std::mutex mu;
    long coll = 0, runs_coll = 0, limits = 0, not_rest = 0, infeasible = 0, plans = 0, moves = 0;
    double min_dist = INFINITY;
    std::vector<double> run_min;  // per run: the trade-off figure (median over runs)
    std::string error;
    auto worker = [&]() {
      for (int i = next++; i < runs; i = next++) {
        sim::SimConfig cfg = sim::defaultSimConfig();
        cfg.behaviour = b;
        cfg.seed = static_cast<unsigned>(1000 + i);
        cfg.duration_s = duration;
        cfg.predictor = predictor;
        cfg.weights_path = weights;
        const std::string& scenario = scenarios[static_cast<std::size_t>(i) % scenarios.size()];
        sim::SimReport r;
        try {  // an exception in a worker thread would terminate: report it as the run's error
          r = sim::runSimulation(cfg, scenario);
        } catch (const std::exception& e) {
          r.error = std::string("unexpected exception: ") + e.what();
        }
        std::lock_guard<std::mutex> lock(mu);
        if (!r.error.empty()) {
          error = r.error;
          continue;
        }
        coll += r.collisions_while_moving;
        runs_coll += r.collisions_while_moving > 0;
        if (r.collisions_while_moving > 0 || r.joint_limit_violations > 0 ||
            r.plans_not_at_rest > 0) {
          unsafe_runs.emplace_back(cfg.seed, scenario);
        }
        limits += r.joint_limit_violations;
        not_rest += r.plans_not_at_rest;
        infeasible += r.infeasible_steps;
        plans += r.plans;
        moves += r.tasks_completed;
        min_dist = std::min(min_dist, r.min_distance_m);
        if (std::isfinite(r.min_distance_m)) run_min.push_back(r.min_distance_m);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (!error.empty()) {
      std::fprintf(stderr, "hri campaign: error: %s\n", error.c_str());
      return kExitBadInput;
    }
    double median_min = NAN;
    if (!run_min.empty()) {
      std::sort(run_min.begin(), run_min.end());
      const std::size_t n = run_min.size();
      median_min = n % 2 ? run_min[n / 2] : 0.5 * (run_min[n / 2 - 1] + run_min[n / 2]);
    }
    std::printf("%-4s %6d %10ld %10ld %10ld %10ld %12.3f %10.1f %8ld %10.3f\n", b.id.c_str(), runs,
                coll, runs_coll, limits, not_rest, min_dist,
                plans ? 100.0 * infeasible / plans : 0.0, moves, median_min);
    std::sort(unsafe_runs.begin(), unsafe_runs.end());
    nlohmann::json unsafe = nlohmann::json::array();
    for (const auto& [seed, scenario] : unsafe_runs) {
      std::printf("  unsafe run: hri sim --behaviour %s --scenario %s --seed %u --duration %g\n",
                  b.id.c_str(), scenario.c_str(), seed, duration);
      unsafe.push_back({{"seed", seed}, {"scenario", scenario}});
    }
    std::fflush(stdout);
    out[b.id] = {{"unsafe_runs", unsafe},
                 {"runs", runs},
                 {"collision_substeps_while_moving", coll},
                 {"runs_with_collision_while_moving", runs_coll},
                 {"joint_limit_violations", limits},
                 {"plans_not_at_rest", not_rest},
                 {"min_distance_m", min_dist},
                 {"median_run_min_distance_m", median_min},
                 {"infeasible_share", plans ? double(infeasible) / plans : 0.0},
                 {"moves_completed", moves}};
    all_safe = all_safe && coll == 0 && limits == 0 && not_rest == 0;
  }
  if (!report.empty()) {
    out["duration_s"] = duration;
    out["predictor"] = predictor;
    out["scenarios"] = scenarios;
    std::ofstream f(report);
    f << out.dump(2) << '\n';
    if (!f) {
      std::fprintf(stderr, "hri campaign: error: %s: write failed\n", report.c_str());
      return kExitBadInput;
    }
  }
  return all_safe ? kExitOk : kExitFailed;
}

}  // namespace hri::app
