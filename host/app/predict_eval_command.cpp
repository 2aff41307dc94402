// hri predict-eval --data PATH [--format human-assembly|csv] [--rate HZ] [--horizon-s S]
//   [--predictor lstm|cv|ca|zero|all] [--weights FILE] [--person NAME] [--report out.json]
// Replays recorded hand trajectories through the predictors and reports ADE / FDE / p95 in mm
// at every 0.1 s step up to the horizon, scored against the raw future samples.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_parse.hpp"
#include "config/data_dir.hpp"
#include "prediction/lstm_weights_file.hpp"
#include "prediction/predictor_evaluation.hpp"
#include "prediction/predictor_factory.hpp"
#include "prediction/trajectory.hpp"

namespace hri::app {

namespace {
std::string stepKey(int k, double dt) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f", (k + 1) * dt);
  return buf;
}
}  // namespace

int runPredictEval(int argc, char** argv) {
  CLI::App cli{"Evaluate hand-motion predictors on recorded trajectories", "hri predict-eval"};
  std::string data, format = "human-assembly", which = "all", report, person, target = "raw";
  std::string weights = config::dataPath(config::kWeightsFile);
  double rate = 15.0, horizon = 0.5;
  cli.add_option("--data", data, "human-assembly root folder, or a csv file (header t,x,y,z)")
      ->required();
  cli.add_option("--format", format, "human-assembly or csv")
      ->check(CLI::IsMember({"human-assembly", "csv"}));
  cli.add_option("--rate", rate, "sampling rate of human-assembly files in Hz (assumed: 15)")
      ->check(hri::cli::positive());
  cli.add_option("--horizon-s", horizon, "prediction horizon in s, a multiple of 0.1 up to 2.0")
      ->check(hri::cli::inRange(0.1, 2.0));
  cli.add_option("--predictor", which, "lstm, cv, ca, zero or all")
      ->check(CLI::IsMember({"lstm", "cv", "ca", "zero", "all"}));
  cli.add_option("--weights", weights, "LSTM weights file (default: the shipped weights)");
  cli.add_option("--person", person, "human-assembly: only this person (e.g. Human2, held out)");
  cli.add_option("--target", target,
                 "raw (default): score against raw samples; median: against the centred "
                 "median over +-0.1 s (diagnostic)")
      ->check(CLI::IsMember({"raw", "median"}));
  cli.add_option("--report", report, "write the JSON report here");
  bool noise_floor = false;
  cli.add_flag("--noise-floor", noise_floor,
               "also score the oracle that knows the future up to the camera noise (centred median "
               "of the raw samples within +-0.1 s): the part of the error no predictor can remove");
  if (auto code = parseOrExit(cli, argc, argv)) return *code;

  const double dt = 0.1;
  const int steps = static_cast<int>(std::lround(horizon / dt));
  if (std::abs(steps * dt - horizon) > 1e-9) {
    std::fprintf(stderr, "hri predict-eval: error: --horizon-s %g is not a multiple of 0.1 s\n",
                 horizon);
    return kExitBadInput;
  }
  prediction::TrajectoryLoadResult loaded = format == "csv"
                                                ? prediction::loadCsvTrajectory(data)
                                                : prediction::loadHumanAssembly(data, rate);
  if (!loaded.ok) {
    std::fprintf(stderr, "hri predict-eval: error: %s\n", loaded.error.c_str());
    return kExitBadInput;
  }
  std::vector<prediction::HandTrajectory> set;
  size_t samples = 0;
  for (auto& t : loaded.trajectories) {
    if (!person.empty() && t.person != person) continue;
    samples += t.t.size();
    set.push_back(std::move(t));
  }
  if (set.empty()) {
    std::fprintf(stderr, "hri predict-eval: error: no trajectories of person '%s' in %s\n",
                 person.c_str(), data.c_str());
    return kExitBadInput;
  }
  const std::vector<std::string> names = which == "all"
                                             ? std::vector<std::string>{"lstm", "cv", "ca", "zero"}
                                             : std::vector<std::string>{which};
  prediction::lstm::ModelFile model;
  bool have_model = false;
  if (which == "all" || which == "lstm") {
    const auto r = prediction::lstm::loadModelFile(weights, &model);
    if (!r.ok) {
      std::fprintf(stderr, "hri predict-eval: error: %s\n", r.error.c_str());
      return kExitBadInput;
    }
    have_model = true;
  }

  prediction::EvaluationConfig config;
  config.dt = dt;
  config.steps = steps;
  config.target_median_halfwidth_s = target == "median" ? 0.1 : 0.0;
  nlohmann::ordered_json out;
  out["predictors"] = nlohmann::ordered_json::object();
  int exit_code = kExitOk;
  std::printf("%-6s %10s %10s %10s %14s %9s %7s\n", "", "ADE mm", "FDE mm", "p95 mm",
              "inference us", "instants", "failed");
  for (const std::string& name : names) {
    std::string err;
    auto p = prediction::makePredictor(name, have_model ? &model : nullptr, &err);
    if (!p) {
      std::fprintf(stderr, "hri predict-eval: error: %s\n", err.c_str());
      return kExitBadInput;
    }
    const prediction::PredictorScores s = prediction::evaluatePredictor(*p, set, config);
    nlohmann::ordered_json j, ade, fde, p95;
    for (int k = 0; k < steps; ++k) {
      ade[stepKey(k, dt)] = s.ade[k] * 1e3;
      fde[stepKey(k, dt)] = s.fde[k] * 1e3;
      p95[stepKey(k, dt)] = s.p95[k] * 1e3;
    }
    j["ade_mm"] = ade;
    j["fde_mm"] = fde;
    j["p95_mm"] = p95;
    j["inference_us"] = s.inference_us;
    j["instants"] = s.instants;
    j["failures"] = s.failures;
    out["predictors"][name] = j;
    std::printf("%-6s %10.2f %10.2f %10.2f %14.2f %9zu %7zu\n", name.c_str(), s.ade.back() * 1e3,
                s.fde.back() * 1e3, s.p95.back() * 1e3, s.inference_us, s.instants, s.failures);
    if (s.instants == 0) {
      std::fprintf(stderr, "hri predict-eval: %s scored no instant (recording too short?)\n",
                   name.c_str());
      exit_code = kExitFailed;
    }
  }
  if (noise_floor) {
    const prediction::PredictorScores s = prediction::oracleScores(set, config, 0.1);
    nlohmann::ordered_json j, ade, fde, p95;
    for (int k = 0; k < steps; ++k) {
      ade[stepKey(k, dt)] = s.ade[k] * 1e3;
      fde[stepKey(k, dt)] = s.fde[k] * 1e3;
      p95[stepKey(k, dt)] = s.p95[k] * 1e3;
    }
    j["ade_mm"] = ade;
    j["fde_mm"] = fde;
    j["p95_mm"] = p95;
    j["instants"] = s.instants;
    j["what"] = "non-causal oracle: centred median of the raw samples within +-0.1 s";
    out["noise_floor"] = j;
    std::printf("%-6s %10.2f %10.2f %10.2f %14s %9zu %7s\n", "floor", s.ade.back() * 1e3,
                s.fde.back() * 1e3, s.p95.back() * 1e3, "-", s.instants, "-");
  }
  std::printf("(at %.1f s; %s targets; %zu trajectories, %zu samples%s)\n", steps * dt,
              target.c_str(), set.size(), samples,
              format == "csv" ? "" : (", assumed " + CLI::detail::to_string(rate) + " Hz").c_str());
  out["data"] = {{"path", data},
                 {"format", format},
                 {"person", person.empty() ? "all" : person},
                 {"trajectories", set.size()},
                 {"samples", samples},
                 {"horizon_s", steps * dt},
                 {"step_s", dt},
                 {"target", target},
                 {"weights", have_model ? weights : ""}};
  out["rate_hz"] = format == "csv" ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(rate);
  if (!report.empty()) {
    std::ofstream f(report);
    f << out.dump(2) << "\n";
    if (!f) {
      std::fprintf(stderr, "hri predict-eval: error: cannot write report '%s'\n", report.c_str());
      return kExitBadInput;
    }
  }
  return exit_code;
}

}  // namespace hri::app
