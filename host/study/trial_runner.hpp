#pragma once
// Runs one trial's behaviour as a child process: `hri sim` (dry run in simulation) or `hri run
// --bus IF` (the arm over CAN). A separate process keeps the web server off the planner's
// real-time path: the planner has its own process, scheduler priority and memory, and a slow or
// crashing request handler cannot delay a plan.
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "study/study_db.hpp"

namespace hri::study {

struct TrialSettings {
  std::string hri_exe;  // the hri binary (normally /proc/self/exe)
  std::string bus;      // empty: simulation; otherwise hri run --bus <bus> (or "loopback")
  std::string scenario = "reach-across";
  double duration_s = 20.0;
  std::string work_dir;  // where the child writes its report and log before they go to the DB
};

// The child's command line for one trial (argv[0] first).
std::vector<std::string> trialCommand(const TrialSettings& s, const std::string& behaviour,
                                      unsigned seed, const std::string& report,
                                      const std::string& log);

class TrialRunner {
 public:
  using Done = std::function<void(const Trial&)>;
  explicit TrialRunner(TrialSettings s) : settings_(std::move(s)) {}
  ~TrialRunner();  // waits for a running trial
  TrialRunner(const TrialRunner&) = delete;
  TrialRunner& operator=(const TrialRunner&) = delete;
  // Starts the child and returns; `done` runs on the runner's thread when it has exited, with
  // status done (exit code 0) or failed, its report, log and console output.
  bool start(const std::string& code, const std::string& condition, unsigned seed, Done done,
             std::string& error);
  std::string mode() const { return settings_.bus.empty() ? "simulation" : "can:" + settings_.bus; }

 private:
  TrialSettings settings_;
  std::mutex mutex_;
  std::thread worker_;
};

}  // namespace hri::study
