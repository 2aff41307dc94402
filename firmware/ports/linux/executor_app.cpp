#include "ports/linux/executor_app.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "bus/socketcan_bus.hpp"
#include "harness/closed_loop.hpp"
#include "harness/scripted_planner.hpp"
#include "ports/linux/bus_cycle.hpp"
#include "ports/linux/executor_config.hpp"
#include "ports/linux/executor_loop.hpp"
#include "ports/linux/periodic_loop.hpp"

namespace hri::firmware::linux_port {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) {
  g_stop = 1;
}

struct Options {
  std::string host_bus, arm_bus, bus, config, log;
  double rate_hz = 0;  // 0: from the config file or the default (250 Hz)
  double duration_s = 0;
  bool fd = false;
  int rt_priority = 80;
  bool no_mlock = false;
};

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
  std::printf("hri-executor: %s\n", rt.message.c_str());
  const double duration = o.duration_s > 0 ? o.duration_s : 5.0;
  const auto cycles = static_cast<std::uint64_t>(std::llround(duration * 1e6 / period_us));
  double max_err = 0;
  JitterStats stats = runPeriodic(period_us, cycles, [&](std::uint64_t) {
    loop->tick();
    const ExecutorOutput& out = loop->node().lastOutput();
    if (out.mode == ExecutorMode::kTracking) {
      max_err =
          std::fmax(max_err, (loop->arm().positions() - out.reference.q).cwiseAbs().maxCoeff());
    }
    return true;
  });
  const auto& c = loop->node().executor().counters();
  std::printf("hri-executor (loopback): rate %.0f Hz, %s\n", 1e6 / period_us,
              stats.summary().c_str());
  std::printf("plans sent %u, accepted %u, rejected %u; max |q - q_ref| while tracking %.2e rad\n",
              loop->plansSent(), c.accepted, loop->node().counters().plans_rejected, max_err);
  return loop->node().counters().plans_rejected == 0 && c.accepted > 0 ? 0 : 1;
}

int runSocketCan(const Options& o, const ExecutorFileConfig& fc, std::uint64_t period_us) {
  bus::SocketCanBus host, arm;
  std::string error;
  if (!host.open(o.host_bus, o.fd, &error)) {
    std::fprintf(stderr, "hri-executor: host bus: %s\n", error.c_str());
    return 1;
  }
  const bool shared = o.arm_bus == o.host_bus;
  if (!shared && !arm.open(o.arm_bus, o.fd, &error)) {
    std::fprintf(stderr, "hri-executor: arm bus: %s\n", error.c_str());
    return 1;
  }
  // Everything the loop touches lives here, set up before the loop: a cycle allocates nothing
  // (tests/firmware/ports/executor_loop_test.cpp runs this loop body under the counting hooks).
  ExecutorLoop loop;
  if (!loop.init(fc.node, host, shared ? nullptr : &arm, monotonicNowUs())) {
    std::fprintf(stderr, "hri-executor: executor configuration rejected\n");
    return 2;
  }
  const RealtimeSetup rt = configureRealtime(!o.no_mlock, o.rt_priority);
  std::printf("hri-executor: %s\n", rt.message.c_str());
  std::printf("hri-executor: running at %.0f Hz on host bus %s, arm bus %s\n", 1e6 / period_us,
              o.host_bus.c_str(), o.arm_bus.c_str());
  std::fflush(stdout);
  const auto cycles = o.duration_s > 0
                          ? static_cast<std::uint64_t>(std::llround(o.duration_s * 1e6 / period_us))
                          : 0;
  g_stop = 0;
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
  JitterStats stats = runPeriodic(period_us, cycles, [&](std::uint64_t now) {
    loop.cycle(now);
    return g_stop == 0;
  });
  std::printf("hri-executor: %s\n", stats.summary().c_str());
  loop.printCounters(stdout);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int runExecutorMain(int argc, char** argv) {
  CLI::App app{
      "hri-executor: the joint-velocity executor (plans from the host bus, CiA 402 drives "
      "on the arm bus)"};
  Options o;
  app.add_option("--host-bus", o.host_bus, "SocketCAN interface carrying plans (e.g. can0)");
  app.add_option("--arm-bus", o.arm_bus,
                 "SocketCAN interface of the drives (may equal --host-bus)");
  app.add_option("--bus", o.bus, "'loopback': in-process simulated drives and scripted planner")
      ->check(CLI::IsMember({"loopback"}));
  app.add_option("--rate", o.rate_hz, "executor / bus cycle rate in Hz (default 250)")
      ->check(CLI::Range(1.0, 10000.0));
  app.add_option("--config", o.config, "key = value configuration file");
  app.add_option("--duration", o.duration_s,
                 "stop after this many seconds (default: run forever; "
                 "loopback: 5 s)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_flag("--fd", o.fd, "use CAN FD frames");
  app.add_option("--rt-priority", o.rt_priority, "SCHED_FIFO priority, 0 = do not ask")
      ->check(CLI::Range(0, 99));
  app.add_flag("--no-mlock", o.no_mlock, "do not lock memory");
  app.add_option("--log", o.log, "candump log file (loopback mode)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const bool loopback = o.bus == "loopback";
  if (!loopback && (o.host_bus.empty() || o.arm_bus.empty())) {
    std::fprintf(stderr, "hri-executor: give --host-bus IF and --arm-bus IF, or --bus loopback\n");
    return 2;
  }
  if (loopback && (!o.host_bus.empty() || !o.arm_bus.empty())) {
    std::fprintf(stderr, "hri-executor: --bus loopback excludes --host-bus/--arm-bus\n");
    return 2;
  }
  ExecutorFileConfig fc;
  if (!o.config.empty()) {
    std::string error;
    if (!loadExecutorConfig(o.config, fc, &error)) {
      std::fprintf(stderr, "hri-executor: %s\n", error.c_str());
      return 2;
    }
  }
  if (o.rate_hz > 0) fc.rate_hz = o.rate_hz;
  const auto period_us = static_cast<std::uint64_t>(std::llround(1e6 / fc.rate_hz));
  return loopback ? runLoopback(o, fc, period_us) : runSocketCan(o, fc, period_us);
}

}  // namespace hri::firmware::linux_port
