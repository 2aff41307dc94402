#include "hil/loopback/loopback_app.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "firmware/ports/linux/command_line.hpp"
#include "firmware/ports/linux/executor_config.hpp"
#include "firmware/ports/linux/periodic_loop.hpp"
#include "hil/harness/closed_loop.hpp"
#include "hil/harness/scripted_planner.hpp"

namespace hri::hil {
namespace {

// The executor's Linux port, which this program runs against the in-process harness.
using firmware::ExecutorMode;
using firmware::ExecutorOutput;
using firmware::linux_port::configureRealtime;
using firmware::linux_port::ExecutorFileConfig;
using firmware::linux_port::FlagSpec;
using firmware::linux_port::JitterStats;
using firmware::linux_port::loadExecutorConfig;
using firmware::linux_port::parseFlagsOrExitCode;
using firmware::linux_port::RealtimeSetup;
using firmware::linux_port::runPeriodic;

struct Options {
  char config[1024] = {};
  char log[1024] = {};
  double rate_hz = 0;  // 0: from the config file or the default (250 Hz)
  double duration_s = 5;
  int rt_priority = 80;
  bool no_mlock = false;
};

constexpr const char* kSynopsis =
    "hri-executor-loopback [--rate HZ] [--config FILE] [--duration S] [--log FILE] "
    "[--rt-priority P] [--no-mlock]\n"
    "the executor in real time against in-process simulated drives and a scripted planner";

JointVector homePose() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8;
  return q;
}

int runLoopback(const Options& o, const ExecutorFileConfig& fc, std::uint64_t period_us) {
  harness::ScriptedPlannerConfig pc;
  JointVector away;
  away << 0.6, 0.2, -0.4, -1.4, 0.5, 2.2, 0.2;
  pc.waypoints = {homePose(), away};
  harness::ClosedLoopConfig lc;
  lc.period_us = static_cast<std::uint32_t>(period_us);
  lc.node = fc.node;
  lc.arm.q0 = homePose();
  lc.log_path = o.log;
  lc.t0_us = 1000000;
  pc.t0_us = lc.t0_us + 200000;
  harness::ScriptedPlanner planner(pc);
  auto loop = std::make_unique<harness::ClosedLoop>(lc, planner);
  const RealtimeSetup rt = configureRealtime(!o.no_mlock, o.rt_priority);
  std::printf("hri-executor-loopback: %s\n", rt.message);
  const auto cycles = static_cast<std::uint64_t>(std::llround(o.duration_s * 1e6 / period_us));
  double max_err = 0;
  const JitterStats stats = runPeriodic(period_us, cycles, [&](std::uint64_t) {
    loop->tick();
    const ExecutorOutput& out = loop->node().lastOutput();
    if (out.mode == ExecutorMode::kTracking) {
      max_err =
          std::fmax(max_err, (loop->arm().positions() - out.reference.q).cwiseAbs().maxCoeff());
    }
    return true;
  });
  const auto& c = loop->node().executor().counters();
  char summary[200];
  std::printf("hri-executor-loopback: rate %.0f Hz, %s\n", 1e6 / period_us,
              stats.summary(summary, sizeof summary));
  std::printf("plans sent %u, accepted %u, rejected %u; max |q - q_ref| while tracking %.2e rad\n",
              loop->plansSent(), c.accepted, loop->node().counters().plans_rejected, max_err);
  return loop->node().counters().plans_rejected == 0 && c.accepted > 0 ? 0 : 1;
}

}  // namespace

int runLoopbackMain(int argc, char** argv) {
  Options o;
  FlagSpec flags[] = {
      FlagSpec::real("--rate", "HZ", &o.rate_hz, 1, 10000,
                     "executor / bus cycle rate in Hz (default 250 or the config file's)"),
      FlagSpec::string("--config", "FILE", o.config, "key = value configuration file"),
      FlagSpec::real("--duration", "S", &o.duration_s, 0.01, 1e5,
                     "run this many seconds (default 5)"),
      FlagSpec::string("--log", "FILE", o.log, "candump log of both in-process buses"),
      FlagSpec::whole("--rt-priority", "P", &o.rt_priority, 0, 99,
                      "SCHED_FIFO priority, 0 = do not ask (default 80)"),
      FlagSpec::toggle("--no-mlock", &o.no_mlock, "do not lock memory"),
  };
  constexpr std::size_t kFlags = sizeof flags / sizeof flags[0];
  const int code =
      parseFlagsOrExitCode("hri-executor-loopback", kSynopsis, argc, argv, flags, kFlags);
  if (code >= 0) return code;
  char error[512];
  ExecutorFileConfig fc;
  if (o.config[0] != '\0' && !loadExecutorConfig(o.config, fc, error, sizeof error)) {
    std::fprintf(stderr, "hri-executor-loopback: %s\n", error);
    return 2;
  }
  if (o.log[0] != '\0') {  // before the run: the harness would run on without a log
    std::FILE* f = std::fopen(o.log, "w");
    if (f == nullptr) {
      std::fprintf(stderr, "hri-executor-loopback: --log %s: cannot create the file\n", o.log);
      return 2;
    }
    std::fclose(f);
  }
  if (o.rate_hz > 0) fc.rate_hz = o.rate_hz;
  const auto period_us = static_cast<std::uint64_t>(std::llround(1e6 / fc.rate_hz));
  return runLoopback(o, fc, period_us);
}

}  // namespace hri::hil
