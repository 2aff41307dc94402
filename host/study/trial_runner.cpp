#include "study/trial_runner.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/child_process.hpp"
#include "study/study_design.hpp"

namespace hri::study {
namespace {

constexpr std::size_t kMaxStoredBytes = 64u << 20;  // a 20 s log is ~1 MB; cap runaway output

std::string readCapped(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::string out;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (out.size() > kMaxStoredBytes) {
      out.resize(kMaxStoredBytes);
      out += "\n(truncated)\n";
      break;
    }
  }
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

std::vector<std::string> trialCommand(const TrialSettings& s, const std::string& behaviour,
                                      unsigned seed, const std::string& report,
                                      const std::string& log) {
  std::vector<std::string> argv = {s.hri_exe};
  if (s.bus.empty()) {
    argv.insert(argv.end(), {"sim", "--seed", std::to_string(seed)});
  } else {
    argv.insert(argv.end(), {"run", "--bus", s.bus});
  }
  argv.insert(argv.end(), {"--behaviour", behaviour, "--scenario", s.scenario, "--duration",
                           fmt(s.duration_s), "--report", report, "--log", log});
  return argv;
}

TrialRunner::~TrialRunner() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (worker_.joinable()) worker_.join();
}

bool TrialRunner::start(const std::string& code, const std::string& condition, unsigned seed,
                        Done done, std::string& error) {
  const Condition* c = findCondition(condition);
  if (c == nullptr) {
    error = "unknown condition '" + condition + "'";
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (worker_.joinable()) worker_.join();  // the previous trial has reported (DB says not running)
  const std::string stem = settings_.work_dir + "/" + code + "-" + condition;
  const std::string report = stem + "-report.json", log = stem + "-log.csv";
  const std::string console = stem + "-console.txt";
  std::error_code ec;
  std::filesystem::create_directories(settings_.work_dir, ec);
  for (const std::string& f : {report, log, console}) std::filesystem::remove(f, ec);
  const std::vector<std::string> args = trialCommand(settings_, c->behaviour, seed, report, log);
  const pid_t pid = spawnChild(args, console, error);
  if (pid < 0) return false;
  Trial t;
  t.code = code;
  t.condition = condition;
  t.mode = mode();
  t.started_at = utcNow();
  worker_ = std::thread([pid, t, report, log, console, done = std::move(done)]() mutable {
    t.exit_code = waitChild(pid);
    t.status = t.exit_code == 0 ? "done" : "failed";
    t.finished_at = utcNow();
    t.report_json = readCapped(report);
    t.log_csv = readCapped(log);
    t.output = readCapped(console);
    done(t);
  });
  return true;
}

}  // namespace hri::study
