// hri study: Experiment 2 (the paper's user study). plan -> serve -> analyse; simulate makes
// synthetic studies with known effects (pipeline checks, power). docs/study.md.
#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli_parse.hpp"
#include "config/data_dir.hpp"
#include "study/child_process.hpp"
#include "study/study_db.hpp"
#include "study/study_design.hpp"
#include "study/study_measures.hpp"
#include "study/study_plan.hpp"
#include "study/study_server.hpp"
#include "study/study_simulation.hpp"

namespace hri::app {
namespace {

using namespace hri::study;

int badInput(const std::string& what) {
  std::fprintf(stderr, "hri study: error: %s\n", what.c_str());
  return kExitBadInput;
}

std::string defaultScript() {
  return config::dataPath(config::kStudyAnalysisScript);
}

// A database for a new study: must not hold participants yet.
std::unique_ptr<StudyDb> openNewStudy(const std::string& path, std::string& error) {
  std::unique_ptr<StudyDb> db = StudyDb::open(path, error);
  if (db && !db->participants().empty()) {
    error = path + ": already holds a study (" + std::to_string(db->participants().size()) +
            " participants); use a new file";
    return nullptr;
  }
  return db;
}

bool storePlan(StudyDb& db, const std::vector<Participant>& ps, unsigned seed,
               const std::string& source, std::string& error) {
  const std::string key = randomToken();
  if (key.empty()) {
    error = "cannot read /dev/urandom for the page tokens";
    return false;
  }
  return db.setMeta("experimenter_key", key, error) &&
         db.setMeta("seed", std::to_string(seed), error) && db.setMeta("source", source, error) &&
         db.setMeta("created", utcNow(), error) && db.addParticipants(ps, error);
}

int plan(const std::string& path, int n, unsigned seed) {
  std::string error;
  std::unique_ptr<StudyDb> db = openNewStudy(path, error);
  if (!db) return badInput(error);
  const std::vector<Participant> ps = makePlan(n, seed);
  if (!storePlan(*db, ps, seed, "plan", error)) return badInput(path + ": " + error);
  std::printf("hri study plan: %d participants, balanced Latin square, seed %u -> %s\n", n, seed,
              path.c_str());
  for (const Participant& p : ps) {
    std::printf("  %s  row %d  %s %s %s %s\n", p.code.c_str(), p.latin_row, p.order[0].c_str(),
                p.order[1].c_str(), p.order[2].c_str(), p.order[3].c_str());
  }
  std::printf("start the server with: hri study serve --db %s (it prints the experimenter page)\n",
              path.c_str());
  return kExitOk;
}

int serve(const std::string& path, ServeSettings s) {
  if (!std::filesystem::exists(path)) return badInput(path + ": no such study database");
  std::string error;
  std::unique_ptr<StudyDb> db = StudyDb::open(path, error);
  if (!db) return badInput(error);
  if (db->participants().empty()) return badInput(path + ": no participants (run hri study plan)");
  if (s.trial.work_dir.empty()) s.trial.work_dir = path + ".trials";
  s.trial.hri_exe = std::filesystem::read_symlink("/proc/self/exe").string();
  // SIGINT/SIGTERM: blocked in every thread, taken by one waiting thread that stops the server.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  StudyServer server(std::move(db), s);
  const int port = server.bind(error);
  if (port < 0) return badInput(error);
  std::printf("hri study serve: %s, trials in %s\n", path.c_str(),
              s.trial.bus.empty() ? "simulation" : ("hri run --bus " + s.trial.bus).c_str());
  std::printf("experimenter page: http://%s:%d/e/%s\n", s.bind.c_str(), port,
              server.experimenterKey().c_str());
  std::fflush(stdout);
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.stop();
  });
  server.serve();
  // serve() also returns if the listener fails; wake the waiter so it can be joined.
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  std::printf("hri study serve: stopped\n");
  return kExitOk;
}

bool writeFile(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) error = path + ": cannot write";
  return static_cast<bool>(out);
}

int runScript(const std::vector<std::string>& args) {
  std::string error;
  const pid_t pid = spawnChild(args, "", error);
  if (pid < 0) return badInput(error);
  const int code = waitChild(pid);
  if (code != 0) {
    std::fprintf(stderr, "hri study: error: %s exited with %d\n", args[1].c_str(), code);
    return code == kExitBadInput ? kExitBadInput : kExitFailed;
  }
  return kExitOk;
}

int analyse(const std::string& path, const std::string& out, const std::string& csv,
            const std::string& python, const std::string& script) {
  if (!std::filesystem::exists(path)) return badInput(path + ": no such study database");
  std::string error;
  std::unique_ptr<StudyDb> db = StudyDb::open(path, error);
  if (!db) return badInput(error);
  const std::vector<MeasureRow> rows = measureRows(db->participants(), db->allAnswers());
  if (rows.empty()) return badInput(path + ": no complete answers to analyse");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return badInput(out + ": " + ec.message());
  const std::string data = csv.empty() ? out + "/data.csv" : csv;
  if (!writeFile(data, measureCsvHeader(false) + measureCsvLines(rows), error)) {
    return badInput(error);
  }
  std::printf("hri study analyse: %zu values -> %s\n", rows.size(), data.c_str());
  std::fflush(stdout);
  return runScript({python, script, "analyse", "--csv", data, "--out", out});
}

nlohmann::json effectsJson(const Effects& e) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, m] : e.measures) {
    j[name] = {{"Intercept", m.intercept},
               {"velocity", m.velocity},
               {"distance", m.distance},
               {"velocity:distance", m.interaction},
               {"participant_sd", m.participant_sd},
               {"residual_sd", m.residual_sd}};
  }
  return j;
}

int simulate(const std::string& path, int n, unsigned seed, const std::string& effects_path,
             int studies, const std::string& out, const std::string& python,
             const std::string& script) {
  Effects effects;
  std::string error;
  if (!loadEffects(effects_path, effects, error)) return badInput(error);
  if (!path.empty()) {
    std::unique_ptr<StudyDb> db = openNewStudy(path, error);
    if (!db) return badInput(error);
    const std::vector<Participant> ps = makePlan(n, seed);
    const std::vector<Answer> answers = simulateAnswers(ps, effects, seed);
    if (!storePlan(*db, ps, seed, "simulate " + effects_path, error) ||
        !db->setAnswers(answers, error)) {
      return badInput(path + ": " + error);
    }
    for (const Participant& p : ps) {
      for (const std::string& c : p.order) {
        if (!db->finishTrial({p.code, c, "done", "synthetic", 0, "", "", "", "", ""}, error)) {
          return badInput(path + ": " + error);
        }
      }
    }
    std::printf("hri study simulate: %d synthetic participants, %zu answers, seed %u -> %s\n", n,
                answers.size(), seed, path.c_str());
    return kExitOk;
  }
  // Many studies: one CSV with a study column, then coverage and power by the analysis script.
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return badInput(out + ": " + ec.message());
  std::string csv = measureCsvHeader(true);
  for (int k = 0; k < studies; ++k) {
    const unsigned s = seed + static_cast<unsigned>(k);
    const std::vector<Participant> ps = makePlan(n, s);
    csv += measureCsvLines(measureRows(ps, simulateAnswers(ps, effects, s)), k);
  }
  const std::string data = out + "/studies.csv", truth = out + "/truth.json";
  nlohmann::json t = {
      {"participants", n},      {"studies", studies},           {"seed", seed},
      {"round", effects.round}, {"effects_file", effects_path}, {"measures", effectsJson(effects)}};
  if (!writeFile(data, csv, error) || !writeFile(truth, t.dump(2) + "\n", error)) {
    return badInput(error);
  }
  std::printf("hri study simulate: %d studies of %d participants -> %s\n", studies, n,
              data.c_str());
  std::fflush(stdout);
  return runScript({python, script, "power", "--csv", data, "--truth", truth, "--out", out});
}

}  // namespace

int runStudy(int argc, char** argv) {
  CLI::App cli{"Experiment 2: the user study (docs/study.md)", "hri study"};
  cli.require_subcommand(1);
  // Debian's interpreter: python3-statsmodels is installed for it (a PATH python3 may be another).
  std::string db, out, csv, effects, python = "/usr/bin/python3", script = defaultScript();
  int participants = 0, studies = 0;
  unsigned seed = 0;
  ServeSettings serve_settings;

  CLI::App* plan_cmd = cli.add_subcommand("plan", "participant codes and counterbalanced orders");
  plan_cmd->add_option("--participants", participants, "number of participants")
      ->required()
      ->check(CLI::Range(1, kMaxParticipants));
  plan_cmd->add_option("--seed", seed, "seed of the codes and of the row order")->required();
  plan_cmd->add_option("--db", db, "new SQLite database")->required();

  CLI::App* serve_cmd =
      cli.add_subcommand("serve", "the web pages of the experimenter and participants");
  serve_cmd->add_option("--db", db, "study database (hri study plan)")->required();
  serve_cmd->add_option("--port", serve_settings.port, "TCP port, 0: any free one")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve_cmd->add_option("--bind", serve_settings.bind, "address to listen on")
      ->capture_default_str();
  serve_cmd->add_option("--bus", serve_settings.trial.bus,
                        "run trials on the arm: hri run --bus IF (default: simulation, hri sim)");
  serve_cmd
      ->add_option("--scenario", serve_settings.trial.scenario, "the hand of a simulated trial")
      ->capture_default_str();
  serve_cmd->add_option("--trial-duration", serve_settings.trial.duration_s, "seconds per trial")
      ->check(hri::cli::inRange(0.5, 3600.0))
      ->capture_default_str();
  serve_cmd->add_option("--trial-seed", serve_settings.trial_seed, "seed of simulated trials")
      ->capture_default_str();
  serve_cmd->add_option(
      "--work-dir", serve_settings.trial.work_dir,
      "trial reports and logs before they go to the database (default DB.trials)");

  CLI::App* analyse_cmd = cli.add_subcommand("analyse", "descriptives and linear mixed models");
  analyse_cmd->add_option("--db", db, "study database")->required();
  analyse_cmd->add_option("--out", out, "output folder (analysis.json, tables, figures)")
      ->required();
  analyse_cmd->add_option("--csv", csv,
                          "also write the data here, long format (default OUT/data.csv)");

  CLI::App* sim_cmd = cli.add_subcommand("simulate", "synthetic participants with known effects");
  sim_cmd->add_option("--participants", participants, "participants per study")
      ->required()
      ->check(CLI::Range(2, kMaxParticipants));
  sim_cmd->add_option("--seed", seed, "seed (study k uses seed + k)")->required();
  sim_cmd->add_option("--effects", effects, "effects file (JSON, docs/study.md)")->required();
  CLI::Option* db_opt = sim_cmd->add_option("--db", db, "one study into this new database");
  CLI::Option* studies_opt =
      sim_cmd->add_option("--studies", studies, "this many studies, analysed: coverage and power")
          ->check(CLI::Range(1, 100000));
  CLI::Option* out_opt = sim_cmd->add_option("--out", out, "output folder for --studies");
  db_opt->excludes(studies_opt);
  studies_opt->needs(out_opt);
  out_opt->needs(studies_opt);
  for (CLI::App* c : {analyse_cmd, sim_cmd}) {
    c->add_option("--python", python, "Python with statsmodels")->capture_default_str();
    c->add_option("--script", script, "the analysis script")->capture_default_str();
  }
  if (auto code = parseOrExit(cli, argc, argv)) return *code;

  if (plan_cmd->parsed()) return plan(db, participants, seed);
  if (serve_cmd->parsed()) return serve(db, serve_settings);
  if (analyse_cmd->parsed()) return analyse(db, out, csv, python, script);
  if (db.empty() && studies == 0)
    return badInput("simulate needs --db FILE or --studies K --out DIR");
  return simulate(db, participants, seed, effects, studies, out, python, script);
}

}  // namespace hri::app
