#include "app/campaign_execution.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "app/campaign_figures.hpp"
#include "app/cli_parse.hpp"
#include "app/sim_options.hpp"
#include "config/data_dir.hpp"
#include "sim/campaign/campaign_report.hpp"
#include "sim/campaign/shard_files.hpp"

namespace hri::app {

namespace {

std::optional<double> targetOf(double bound) {
  return std::isnan(bound) ? std::nullopt : std::optional<double>(bound);
}

void addTargetOption(CLI::App& cli, double& bound) {
  cli.add_option("--target-bound", bound,
                 "print how many failure-free runs give a one-sided 95 % upper bound <= this on "
                 "the per-run probability of an unsafe run (e.g. 1e-5)")
      ->check(hri::cli::inRange(1e-12, 0.5));
}

std::string fmt(const nlohmann::json& v, const char* f, double scale = 1.0) {
  if (!v.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), f, v.get<double>() * scale);
  return buf;
}

void printTable(const nlohmann::json& report) {
  const bool sweep = report["kind"] == "sweep";
  std::printf("%-13s %5s %5s %6s %6s %9s %9s %6s %7s %8s %8s %8s %7s %7s %7s %7s %8s\n", "group",
              "vmax", "dmax", "runs", "unsafe", "ci95_hi", "up95_1s", "coll", "contact", "min_m",
              "med_min", "s/move", "dev_m", "pk/nom", "infeas%", "fixed%", "p99_ms");
  for (const nlohmann::json& g : report[sweep ? "cells" : "behaviours"]) {
    const nlohmann::json& u = g["unsafe_runs"];
    std::printf(
        "%-13s %5.2f %5.2f %6ld %6ld %9.2e %9.2e %6ld %7ld %8s %8s %8s %7s %7s %7s %7s %8s\n",
        g["id"].get<std::string>().c_str(), g["vmax"].get<double>(), g["dmax"].get<double>(),
        g["runs"].get<long>(), u["count"].get<long>(), u["ci95"][1].get<double>(),
        u["upper95_one_sided"].get<double>(), g["collision_while_moving_runs"]["count"].get<long>(),
        g["contact_runs"]["count"].get<long>(), fmt(g["min_clearance_m"], "%.3f").c_str(),
        fmt(g["median_run_min_clearance_m"], "%.3f").c_str(),
        fmt(g["task_time_per_move_s"], "%.2f").c_str(),
        fmt(g["first_deviation_median_m"], "%.3f").c_str(),
        fmt(g["peak_over_nominal_speed_median"], "%.2f").c_str(),
        fmt(g["infeasible_share"], "%.1f", 100.0).c_str(),
        fmt(g["fixed_part_stop_share"], "%.1f", 100.0).c_str(),
        fmt(g["timing"]["mpc_p99_ms_median_run"], "%.2f").c_str());
    char who[64];
    if (sweep) {
      std::snprintf(who, sizeof(who), "--vmax %g --dmax %g", g["vmax"].get<double>(),
                    g["dmax"].get<double>());
    } else {
      std::snprintf(who, sizeof(who), "--behaviour %s", g["id"].get<std::string>().c_str());
    }
    if (report["spec"].value("plant", std::string("ideal")) != "ideal") {
      std::printf(
          "  physics: contacts %ld, while moving %ld (plan moving %ld), human-initiated %ld, "
          "ISO/TS 15066 "
          "violations %ld, max force %.1f N (while moving %.1f N), joint-limit violations own %ld "
          "/ pushed by the person %ld\n",
          g["contacts"].get<long>(), g["contacts_while_moving"].get<long>(),
          g.value("contacts_while_plan_moving", 0L), g.value("human_initiated_contacts", 0L),
          g["iso_ts_15066_violations"].get<long>(), g["max_contact_force_n"].get<double>(),
          g.value("max_contact_force_while_moving_n", 0.0), g["joint_limit_violations"].get<long>(),
          g.value("joint_limit_violations_pushed_by_human", 0L));
    }
    if (g.contains("true_arm")) {  // the true arm per part: runs with contact while moving, min
      std::printf("  true arm (runs in contact while moving / min clearance m):");
      for (const auto& [part, f] : g["true_arm"].items()) {
        std::printf(" %s %ld / %s", part.c_str(),
                    f["collision_while_moving_runs"]["count"].get<long>(),
                    fmt(f["min_clearance_m"], "%.3f").c_str());
      }
      std::printf("\n");
    }
    for (const nlohmann::json& run : g["unsafe_run_list"]) {
      std::printf("  unsafe run: hri sim %s --scenario %s --seed %u --duration %g\n", who,
                  run["scenario"].get<std::string>().c_str(), run["seed"].get<unsigned>(),
                  report["spec"]["duration_s"].get<double>());
    }
  }
  std::printf(
      "unsafe: runs with a collision while moving, a joint-limit violation or a plan not at rest; "
      "ci95_hi: upper end of the two-sided 95 %% Clopper-Pearson interval; up95_1s: one-sided "
      "95 %% upper bound; infeas%%: MPC cycles without a fresh optimal plan; fixed%%: the part of "
      "infeas%% where the "
      "hand within the margin of a robot part no joint moves (docs/qp.md)\n");
  if (report.contains("target_bound")) {
    const nlohmann::json& t = report["target_bound"];
    std::printf(
        "target bound %.3g per run: %ld runs without an unsafe one give a one-sided 95 %% upper "
        "bound below it (%ld for the two-sided interval's upper end)\n",
        t["bound"].get<double>(), t["runs_needed_without_failure_one_sided95"].get<long>(),
        t["runs_needed_without_failure_two_sided95"].get<long>());
  }
}

bool allSafe(const nlohmann::json& report) {
  for (const nlohmann::json& g : report[report["kind"] == "sweep" ? "cells" : "behaviours"]) {
    if (g["unsafe_runs"]["count"].get<long>() > 0) return false;
  }
  return true;
}

// Table, report file and figures of a finished campaign; the exit code.
int present(const char* name, const campaign::CampaignSpec& spec,
            const std::vector<campaign::RunRecord>& records, nlohmann::json timing,
            const std::string& report_path, const std::string& figures_dir, double target) {
  nlohmann::json report = campaign::buildReport(spec, records, targetOf(target));
  report["timing"] = std::move(timing);
  printTable(report);
  if (!report_path.empty()) {
    std::ofstream f(report_path);
    f << report.dump(2) << '\n';
    f.flush();
    if (!f) {
      std::fprintf(stderr, "%s: error: %s: write failed\n", name, report_path.c_str());
      return kExitBadInput;
    }
    std::printf("wrote %s\n", report_path.c_str());
  }
  if (!figures_dir.empty()) {
    std::string error;
    if (!writeCampaignFigures(figures_dir, report, records, error)) {
      std::fprintf(stderr, "%s: error: %s\n", name, error.c_str());
      return kExitBadInput;
    }
    std::printf("wrote the figures (PNG + SVG) into %s\n", figures_dir.c_str());
  }
  std::fflush(stdout);
  return allSafe(report) ? kExitOk : kExitFailed;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurmScriptPath() {
  const char* env = std::getenv("HRI_SLURM_SCRIPT");
  return env && *env ? std::string(env) : hri::config::dataPath(hri::config::kSlurmArrayScript);
}

std::string selfExe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "hri" : p.string();
}

// The command line of one array task: this command without the options that only the
// submitting side uses (--slurm, --report, --figures, --target-bound, --threads, --out).
std::string taskArguments(int argc, char** argv, int threads, const std::string& out) {
  const std::vector<std::string> dropped = {"--slurm",        "--report",  "--figures",
                                            "--target-bound", "--threads", "--out"};
  std::string args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    bool drop = false;
    for (const std::string& d : dropped) {
      if (a == d) {
        drop = true;
        ++i;  // and its value
      } else if (a.rfind(d + "=", 0) == 0) {
        drop = true;
      }
    }
    if (!drop) args += " " + shellQuote(a);
  }
  return args + " --threads " + std::to_string(threads) + " --out " + shellQuote(out);
}

}  // namespace

void addCampaignSpecOptions(CLI::App& cli, campaign::CampaignSpec& spec, const char* runs_help) {
  cli.add_option("--runs", spec.runs_per_group, runs_help)
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cli.add_option("--duration", spec.duration_s, "simulated seconds per run")
      ->check(hri::cli::inRange(1.0, 600.0))
      ->capture_default_str();
  cli.add_option("--predictor", spec.predictor,
                 "lstm+cv|lstm|cv|ca|zero|reach|reach:<cap m>|<a>+<b>")
      ->capture_default_str();
  cli.add_option("--scenarios", spec.scenarios, "scenarios to cycle through");
  cli.add_option("--plant", spec.plant, "the arm of every run: ideal | mujoco (docs/physics.md)")
      ->check(CLI::IsMember({"ideal", "mujoco"}))
      ->capture_default_str();
  cli.add_option("--weights", spec.weights,
                 "LSTM weights / inflation radii file (default: the shipped weights)");
  addTriggerOption(cli, spec.trigger);
  addDriveFeedforwardOption(cli, spec.drive_feedforward);
  cli.add_option("--human", spec.human,
                 "what the planner avoids: hand (the paper) or arm (hand, forearm, upper arm)")
      ->check(CLI::IsMember({"hand", "arm"}))
      ->capture_default_str();
}

void addCampaignRunOptions(CLI::App& cli, CampaignRunOptions& o) {
  cli.add_option("--threads", o.threads, "worker threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cli.add_option("--shard", o.shard,
                 "run only shard K of N (K/N, 1-based; runs with index % N == K-1) and write it "
                 "to --out; merge the folders with `merge`");
  cli.add_option("--out", o.out, "folder for this shard's results (with --shard or --slurm)");
  cli.add_option(
         "--slurm", o.slurm,
         "submit as N Slurm array tasks (sbatch --wait, host/sim/campaign/hri-array.sbatch), "
         "then merge; needs --out on a file system the nodes share")
      ->check(CLI::Range(1, 100000));
  cli.add_option("--report", o.report, "write the JSON report here");
  cli.add_option("--figures", o.figures, "write the figures (PNG + SVG) into this folder");
  addTargetOption(cli, o.target_bound);
}

int executeCampaign(const char* name, const campaign::CampaignSpec& spec,
                    const CampaignRunOptions& o, int argc, char** argv) {
  if (badOutputPath(name, {checkOutputFile("--report", o.report)})) return kExitBadInput;
  if ((!o.shard.empty() || o.slurm > 0) && o.out.empty()) {
    std::fprintf(stderr, "%s: error: --shard and --slurm need --out DIR\n", name);
    return kExitBadInput;
  }
  if (!o.shard.empty() && o.slurm > 0) {
    std::fprintf(stderr, "%s: error: give either --shard or --slurm, not both\n", name);
    return kExitBadInput;
  }
  if (o.slurm > 0) {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) {
      std::fprintf(stderr, "%s: error: %s: %s\n", name, o.out.c_str(), ec.message().c_str());
      return kExitBadInput;
    }
    // Old shards in the folder would be merged with the new ones.
    for (const auto& entry : std::filesystem::directory_iterator(o.out, ec)) {
      if (entry.path().filename().string().rfind(spec.kind + "-shard-", 0) == 0) {
        std::fprintf(stderr, "%s: error: %s already holds shard files: give an empty folder\n",
                     name, o.out.c_str());
        return kExitBadInput;
      }
    }
    const std::string sub = std::string(name).substr(std::string(name).find(' ') + 1);
    const std::string cmd = "sbatch --wait --array=1-" + std::to_string(o.slurm) +
                            " --cpus-per-task=" + std::to_string(o.threads) +
                            " --output=" + shellQuote(o.out + "/slurm-%A_%a.out") + " " +
                            shellQuote(slurmScriptPath()) + " " + std::to_string(o.slurm) + " " +
                            shellQuote(selfExe()) + " " + sub +
                            taskArguments(argc, argv, o.threads, o.out);
    std::printf("%s: %s\n", name, cmd.c_str());
    std::fflush(stdout);
    const int status = std::system(cmd.c_str());
    if (status != 0) {
      std::fprintf(stderr, "%s: error: sbatch failed (status %d); task logs in %s\n", name, status,
                   o.out.c_str());
      return kExitFailed;
    }
    campaign::MergedShards merged;
    std::string error;
    if (!campaign::mergeShards({o.out}, spec.kind, merged, error)) {
      std::fprintf(stderr, "%s: error: %s\n", name, error.c_str());
      return kExitBadInput;
    }
    return present(name, merged.spec, merged.records,
                   {{"shards", merged.shards}, {"shard_wall_s_sum", merged.wall_s_sum}}, o.report,
                   o.figures, o.target_bound);
  }
  campaign::Shard shard;
  std::string error;
  if (!o.shard.empty() && !campaign::parseShard(o.shard, shard, error)) {
    std::fprintf(stderr, "%s: error: %s\n", name, error.c_str());
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<campaign::RunRecord> records;
  if (!campaign::runShard(spec, shard, o.threads, records, error)) {
    std::fprintf(stderr, "%s: error: %s\n", name, error.c_str());
    return kExitBadInput;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %zu runs in %.1f s on %d threads (%.2f runs/s)\n", name, records.size(), wall,
              o.threads, records.size() / wall);
  if (!o.out.empty()) {
    if (const std::string err = campaign::writeShardFile(o.out, spec, shard, records, wall);
        !err.empty()) {
      std::fprintf(stderr, "%s: error: %s\n", name, err.c_str());
      return kExitBadInput;
    }
    std::printf("wrote %s/%s\n", o.out.c_str(), campaign::shardFileName(spec.kind, shard).c_str());
    if (o.report.empty() && o.figures.empty()) return kExitOk;  // the merge says if it is safe
  }
  if (shard.n > 1 && (!o.report.empty() || !o.figures.empty())) {
    std::fprintf(stderr, "%s: error: one shard has no report: merge the shards\n", name);
    return kExitBadInput;
  }
  return present(name, spec, records,
                 {{"wall_s", wall}, {"threads", o.threads}, {"runs_per_s", records.size() / wall}},
                 o.report, o.figures, o.target_bound);
}

int mergeCampaign(const char* name, const std::string& kind, int argc, char** argv) {
  const std::string title = std::string(name) + " merge";
  CLI::App cli{"Merge shard folders into one report (identical to an unsharded run)", title};
  std::vector<std::string> dirs;
  std::string report, figures;
  double target = NAN;
  cli.add_option("dirs", dirs, "folders with shard files")->required();
  cli.add_option("--report", report, "write the JSON report here");
  cli.add_option("--figures", figures, "write the figures (PNG + SVG) into this folder");
  addTargetOption(cli, target);
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  campaign::MergedShards merged;
  std::string error;
  if (!campaign::mergeShards(dirs, kind, merged, error)) {
    std::fprintf(stderr, "%s: error: %s\n", title.c_str(), error.c_str());
    return kExitBadInput;
  }
  std::printf("%s: %d shards, %zu runs\n", title.c_str(), merged.shards, merged.records.size());
  return present(title.c_str(), merged.spec, merged.records,
                 {{"shards", merged.shards}, {"shard_wall_s_sum", merged.wall_s_sum}}, report,
                 figures, target);
}

}  // namespace hri::app
