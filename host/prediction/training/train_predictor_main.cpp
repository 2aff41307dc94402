// hri-train-predictor: trains the encoder-decoder LSTM on human-assembly wrist trajectories of one
// person, validates every predictor on the other person, and writes the weights file with the
// training metadata and the validated per-step p95 errors (the planner's inflation radii).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "cli/guarded_main.hpp"
#include "cli/output_paths.hpp"
#include "cli/parse_flags.hpp"
#include "cli/range_validator.hpp"
#include "config/data_dir.hpp"
#include "prediction/baseline_predictors.hpp"
#include "prediction/lstm_predictor.hpp"
#include "prediction/lstm_weights_file.hpp"
#include "prediction/predictor_evaluation.hpp"
#include "prediction/predictor_factory.hpp"
#include "prediction/training/lstm_trainer.hpp"
#include "prediction/training/synthetic_reaches.hpp"

using namespace hri::prediction;

namespace {
std::vector<HandTrajectory> select(const std::vector<HandTrajectory>& all,
                                   const std::string& person, const std::string& task,
                                   bool want_task) {
  std::vector<HandTrajectory> out;
  for (const auto& t : all) {
    if (t.person != person) continue;
    if (!task.empty() && (t.task == task) != want_task) continue;
    out.push_back(t);
  }
  return out;
}
}  // namespace

static int runMain(int argc, char** argv) {
  CLI::App app{"Train the encoder-decoder LSTM hand predictor (own BPTT with Eigen)",
               "hri-train-predictor"};
  std::string data = hri::config::dataPath(hri::config::kHumanAssemblyDir);
  std::string out_path = "lstm_hand_predictor.txt";
  std::string train_person = "Human1", val_person = "Human2", holdout_task;
  double rate = 15.0;
  training::TrainerConfig cfg;
  app.add_option("--data", data, "human-assembly root (TaskN/HumanM/trialK.txt)");
  app.add_option("--rate", rate, "assumed sampling rate of the recordings (Hz)")
      ->check(hri::cli::positive());
  app.add_option("--train-person", train_person, "person to train on");
  app.add_option("--val-person", val_person, "held-out person to validate on");
  app.add_option("--holdout-task", holdout_task,
                 "task of the training person left out of training and reported as a dev set");
  std::string val_task;
  app.add_option(
      "--val-task", val_task,
      "split by task instead: train on the other tasks of both people, validate on this");
  app.add_option("--epochs", cfg.epochs)->check(hri::cli::positive());
  app.add_option("--batch", cfg.batch)->check(hri::cli::positive());
  app.add_option("--lr", cfg.learning_rate)->check(hri::cli::inRange(1e-9, 1.0));
  app.add_option("--lr-decay", cfg.lr_decay)->check(hri::cli::inRange(0.0, 1.0));
  app.add_option("--seed", cfg.seed);
  app.add_option("--huber", cfg.huber_delta, "Huber loss threshold (normalised units)")
      ->check(hri::cli::positive());
  app.add_option("--max-batches", cfg.max_batches_per_epoch, "batches per epoch (smoke tests)")
      ->check(hri::cli::nonNegative());
  app.add_option("--baseline-gain", cfg.baseline_gain,
                 "output = network + gain x newest input increment (1: residual over constant "
                 "velocity, 0: plain network)")
      ->check(hri::cli::inRange(0.0, 1.0));
  training::SyntheticReachConfig syn;
  syn.trajectories = 0;
  int synthetic_val = 0;
  std::uint64_t synthetic_val_seed = 2;
  app.add_option("--synthetic", syn.trajectories,
                 "synthetic minimum-jerk reach trajectories added to training (20 s each)")
      ->check(hri::cli::nonNegative());
  app.add_option("--synthetic-seed", syn.seed, "seed of the synthetic training trajectories");
  app.add_option("--synthetic-val", synthetic_val,
                 "synthetic trajectories for validation (own seed, never trained on)")
      ->check(hri::cli::nonNegative());
  app.add_option(
      "--synthetic-val-seed", synthetic_val_seed,
      "seed of the synthetic validation trajectories (must differ from --synthetic-seed)");
  app.add_option("--synthetic-max-speed", syn.max_peak_speed, "peak speed bound of the reaches")
      ->check(hri::cli::positive());
  app.add_option("--synthetic-noise", syn.noise_sigma_m, "per-axis Gaussian noise (m)")
      ->check(hri::cli::nonNegative());
  std::string radii = "real";
  app.add_option("--radii", radii,
                 "stored inflation radii: p95 on the held-out person ('real') or the per-step "
                 "maximum of that and the synthetic validation p95 ('max')")
      ->check(CLI::IsMember({"real", "max"}));
  std::string vr_data, vr_val_persons = "p17,p19,p20,p21", augment_rates;
  double vr_spacing = 0.2;
  int ha_repeat = 1;
  app.add_option("--vr-data", vr_data,
                 "VR pick-and-place recordings (file or folder, header trial,t,x,y,z) added to "
                 "training, split by person");
  app.add_option("--vr-val-persons", vr_val_persons,
                 "VR persons held out for validation (comma list), all others are trained on");
  app.add_option("--vr-window-spacing-s", vr_spacing,
                 "VR training windows at least this far apart (s; the 90 Hz windows overlap)")
      ->check(hri::cli::inRange(0.0, 10.0));
  app.add_option("--augment-rates", augment_rates,
                 "rate augmentation: comma list of Hz; every training trajectory recorded faster "
                 "is added again resampled to each rate (e.g. 15,30)");
  app.add_option("--ha-repeat", ha_repeat,
                 "human-assembly training windows repeated this often (balances the VR windows)")
      ->check(CLI::Range(1, 100));
  app.add_option("--out", out_path, "weights file to write");
  if (auto code = hri::cli::parseOrExit(app, argc, argv)) return *code;
  if (hri::cli::badOutputPath("hri-train-predictor",
                              {hri::cli::checkOutputFile("--out", out_path)})) {
    return 2;
  }

  const TrajectoryLoadResult loaded = loadHumanAssembly(data, rate);
  if (!loaded.ok) {
    std::fprintf(stderr, "hri-train-predictor: %s\n", loaded.error.c_str());
    return 2;
  }
  auto train = select(loaded.trajectories, train_person, holdout_task, false);
  const auto dev = holdout_task.empty()
                       ? std::vector<HandTrajectory>{}
                       : select(loaded.trajectories, train_person, holdout_task, true);
  auto val = select(loaded.trajectories, val_person, "", false);
  if (!val_task.empty()) {  // task split: both people in training, one task held out
    train.clear();
    val.clear();
    for (const auto& t : loaded.trajectories) (t.task == val_task ? val : train).push_back(t);
  }
  if (train.empty() || val.empty()) {
    std::fprintf(stderr, "hri-train-predictor: no trajectories for person '%s' or '%s'\n",
                 train_person.c_str(), val_person.c_str());
    return 2;
  }
  if (syn.trajectories > 0 && synthetic_val > 0 && syn.seed == synthetic_val_seed) {
    std::fprintf(stderr,
                 "hri-train-predictor: --synthetic-seed and --synthetic-val-seed are equal\n");
    return 2;
  }
  // VR pick-and-place: split by person; trained on with its own window spacing.
  std::vector<HandTrajectory> vr_train, vr_val;
  std::vector<std::string> vr_val_list;
  {
    std::stringstream ss(vr_val_persons);
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (!item.empty()) vr_val_list.push_back(item);
    }
  }
  if (!vr_data.empty()) {
    const TrajectoryLoadResult vr = loadVrPickPlace(vr_data);
    if (!vr.ok) {
      std::fprintf(stderr, "hri-train-predictor: %s\n", vr.error.c_str());
      return 2;
    }
    for (const auto& t : vr.trajectories) {
      const bool held =
          std::find(vr_val_list.begin(), vr_val_list.end(), t.person) != vr_val_list.end();
      (held ? vr_val : vr_train).push_back(t);
    }
    if (vr_train.empty() || vr_val.empty()) {
      std::fprintf(stderr, "hri-train-predictor: the VR split by '%s' leaves no %s persons\n",
                   vr_val_persons.c_str(), vr_train.empty() ? "training" : "validation");
      return 2;
    }
  }
  std::vector<double> rates;
  {
    std::stringstream ss(augment_rates);
    std::string item;
    while (std::getline(ss, item, ',')) {
      char* end = nullptr;
      const double r = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || !(r >= 5.0 && r <= 240.0)) {
        std::fprintf(stderr,
                     "hri-train-predictor: --augment-rates: '%s' is not a rate in Hz "
                     "(5-240)\n",
                     item.c_str());
        return 2;
      }
      rates.push_back(r);
    }
  }
  std::vector<HandTrajectory> vr_augmented;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    for (const auto* set : {&train, &vr_train}) {
      for (auto& t : training::resampleToRate(*set, rates[i], cfg.seed * 1000 + i)) {
        vr_augmented.push_back(std::move(t));
      }
    }
  }
  const std::size_t real_train_count = train.size();
  if (syn.trajectories > 0) {
    for (auto& t : training::makeSyntheticReaches(syn)) train.push_back(std::move(t));
  }
  training::SyntheticReachConfig syn_val = syn;
  syn_val.trajectories = synthetic_val;
  syn_val.seed = synthetic_val_seed;
  const auto synth_val = training::makeSyntheticReaches(syn_val);
  // Without VR data the scale comes from the human-assembly windows exactly as before; with it,
  // from all training windows (built once at scale 1 and divided, to save a pass over 2M samples).
  const double scale_ha = training::incrementScale(train);
  auto train_samples = training::buildSamples(train, vr_data.empty() ? scale_ha : 1.0);
  const std::size_t ha_windows = train_samples.size();
  for (int r = 1; r < ha_repeat; ++r) {
    train_samples.insert(train_samples.end(), train_samples.begin(),
                         train_samples.begin() + static_cast<long>(ha_windows));
  }
  {
    auto vr_samples = training::buildSamples(vr_train, 1.0, vr_spacing);
    auto aug_samples = training::buildSamples(vr_augmented, 1.0, vr_spacing);
    std::printf(
        "windows: human-assembly %zu x %d, VR %zu, rate-augmented %zu (%zu trajectories "
        "at %s Hz)\n",
        ha_windows, ha_repeat, vr_samples.size(), aug_samples.size(), vr_augmented.size(),
        augment_rates.empty() ? "no other" : augment_rates.c_str());
    train_samples.insert(train_samples.end(), vr_samples.begin(), vr_samples.end());
    train_samples.insert(train_samples.end(), aug_samples.begin(), aug_samples.end());
  }
  double scale = scale_ha;
  if (!vr_data.empty()) {
    double ss = 0.0;
    for (const auto& w : train_samples) ss += w.x.squaredNorm();
    scale = std::max(
        std::sqrt(ss / (static_cast<double>(train_samples.size()) * 3 * lstm::kWindow)), 1e-4);
    for (auto& w : train_samples) {
      w.x /= scale;
      w.target /= scale;
    }
  }
  const auto dev_samples = training::buildSamples(dev, scale);
  const auto val_samples = training::buildSamples(val, scale);
  std::printf("scale %.5f m, %zu train / %zu dev / %zu val windows, %d parameters\n", scale,
              train_samples.size(), dev_samples.size(), val_samples.size(),
              training::LstmTrainer::parameterCount());
  training::LstmTrainer trainer(cfg);
  for (int e = 0; e < cfg.epochs; ++e) {
    const double tl = trainer.trainEpoch(train_samples);
    std::printf("epoch %2d train %.5f dev %.5f\n", e + 1, tl,
                dev_samples.empty() ? 0.0 : trainer.meanLoss(dev_samples));
    std::fflush(stdout);
    // A diverged run (loss inf/NaN) must not write a weights file: exit 1, nothing written.
    if (!std::isfinite(tl)) {
      std::fprintf(stderr,
                   "hri-train-predictor: training diverged at epoch %d (train loss %g); no "
                   "weights written: lower --lr (now %g) or --epochs\n",
                   e + 1, tl, cfg.learning_rate);
      return 1;
    }
  }

  lstm::ModelFile model;
  model.weights = trainer.toNetwork();
  if (!trainer.parameters().allFinite()) {
    std::fprintf(stderr,
                 "hri-train-predictor: the trained network holds non-finite weights; no weights "
                 "written: lower --lr (now %g)\n",
                 cfg.learning_rate);
    return 1;
  }
  model.scale_m = scale;
  std::ostringstream cmd;
  for (int i = 0; i < argc; ++i) cmd << (i ? " " : "") << argv[i];
  model.meta["command"] = cmd.str();
  model.meta["data"] =
      "human-assembly wrists (tests/data/human-assembly), both wrists" +
      std::string(vr_data.empty() ? "" : " + VR pick-and-place right hand (vr_data)") +
      std::string(syn.trajectories > 0 ? " + synthetic minimum-jerk reaches (see synthetic)" : "");
  if (!vr_data.empty()) {
    model.meta["vr_data"] = "data/vr-pick-place (ischtz/jov2023-vr-objects, MIT), " +
                            std::to_string(vr_train.size()) + " trials trained, " +
                            std::to_string(vr_val.size()) + " held out (persons " + vr_val_persons +
                            "), windows every " + std::to_string(vr_spacing) + " s";
  }
  model.meta["augment_rates_hz"] = augment_rates.empty() ? "none" : augment_rates;
  model.meta["ha_repeat"] = std::to_string(ha_repeat);
  if (syn.trajectories > 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%d x %.0f s, seed %llu, peak %.2f-%.2f m/s, %.2f-%.2f m, pauses <= %.1f s, "
                  "noise %.4f m + %.3f jumps <= %.2f m; validation %d, seed %llu",
                  syn.trajectories, syn.duration_s, static_cast<unsigned long long>(syn.seed),
                  syn.min_peak_speed, syn.max_peak_speed, syn.min_distance_m, syn.max_distance_m,
                  syn.max_pause_s, syn.noise_sigma_m, syn.jump_probability, syn.max_jump_m,
                  synthetic_val, static_cast<unsigned long long>(synthetic_val_seed));
    model.meta["synthetic"] = buf;
  }
  model.meta["baseline_gain"] = std::to_string(cfg.baseline_gain);
  model.meta["radii"] =
      radii == "max" && !synth_val.empty()
          ? "per-step max of the p95 on " + val_person + " and on the synthetic validation set"
          : "per-step p95 on the validation set";
  model.meta["rate_hz"] = std::to_string(rate);
  model.meta["split"] =
      !val_task.empty()
          ? "by task: train=all tasks but " + val_task + " (both people) validate=" + val_task
          : "by person: train=" + train_person +
                (holdout_task.empty() ? "" : " without " + holdout_task) +
                " validate=" + val_person;
  model.meta["seed"] = std::to_string(cfg.seed);
  model.meta["training"] =
      "own BPTT (Eigen), Adam lr=" + std::to_string(cfg.learning_rate) +
      " decay=" + std::to_string(cfg.lr_decay) + " batch=" + std::to_string(cfg.batch) +
      " epochs=" + std::to_string(cfg.epochs) + " huber_delta=" + std::to_string(cfg.huber_delta);
  model.meta["normalisation"] =
      "inputs/outputs = 0.1 s increments of the filtered position / scale";
  model.meta["train_windows"] = std::to_string(train_samples.size());
  model.meta["train_trajectories"] = std::to_string(real_train_count) + " real + " +
                                     std::to_string(train.size() - real_train_count) + " synthetic";

  // Validate every predictor on the held-out person: ADE table and per-step p95 (inflation radii).
  EvaluationConfig ec;
  ec.dt = lstm::kGridS;
  ec.steps = lstm::kSteps;
  std::map<std::string, std::vector<double>> real_p95;
  auto evalSet = [&](const std::vector<HandTrajectory>& set, const char* label, int store) {
    for (const char* name : {"lstm", "cv", "ca", "zero", "kcv", "imm"}) {
      std::string err;
      auto p = makePredictor(name, &model, &err);
      const PredictorScores s = evaluatePredictor(*p, set, ec);
      std::printf(
          "%s %-5s ADE@0.5 %.1f mm  FDE@0.5 %.1f mm  ADE@1.0 %.1f mm  p95@0.5 %.1f mm (%zu "
          "instants, %zu failed)\n",
          label, name, s.ade[4] * 1e3, s.fde[4] * 1e3, s.ade[9] * 1e3, s.p95[4] * 1e3, s.instants,
          s.failures);
      if (store == 2) {  // synthetic validation: raise the radii where it is worse
        if (radii == "max") {
          std::vector<double>& r = model.uncertainty_p95[name];
          for (std::size_t k = 0; k < r.size() && k < s.p95.size(); ++k) {
            r[k] = std::max(real_p95[name][k], s.p95[k]);
          }
        }
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f", s.ade[4] * 1e3);
        model.meta[std::string("synthetic_val_ade_0.5s_mm.") + name] = buf;
      }
      if (store == 1) {
        real_p95[name] = s.p95;
        model.uncertainty_p95[name] = s.p95;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f", s.ade[4] * 1e3);
        model.meta[std::string("val_ade_0.5s_mm.") + name] = buf;
      }
    }
  };
  if (!dev.empty()) evalSet(dev, "dev", 0);
  evalSet(val, "val", 1);
  if (!vr_val.empty()) {  // reported and stored as metadata; the radii stay human-assembly's
    EvaluationConfig vc = ec;
    vc.score_spacing_s = 0.05;
    for (const char* name : {"lstm", "cv", "zero"}) {
      std::string err;
      auto p = makePredictor(name, &model, &err);
      const PredictorScores s = evaluatePredictor(*p, vr_val, vc);
      std::printf("vr  %-5s ADE@0.5 %.1f mm  FDE@0.5 %.1f mm  p95@0.5 %.1f mm (%zu instants)\n",
                  name, s.ade[4] * 1e3, s.fde[4] * 1e3, s.p95[4] * 1e3, s.instants);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f", s.ade[4] * 1e3);
      model.meta[std::string("vr_val_ade_0.5s_mm.") + name] = buf;
    }
  }
  if (!synth_val.empty()) evalSet(synth_val, "syn", 2);
  std::string err;
  if (!lstm::saveModelFile(out_path, model, &err)) {
    std::fprintf(stderr, "hri-train-predictor: %s\n", err.c_str());
    return 1;
  }
  std::printf("wrote %s\n", out_path.c_str());
  return 0;
}

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-train-predictor", [&] { return runMain(argc, argv); });
}
