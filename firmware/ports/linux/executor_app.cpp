#include "firmware/ports/linux/executor_app.hpp"

#include <net/if.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>

#include <hri/transport/socketcan_bus.hpp>
#include "firmware/ports/linux/command_line.hpp"
#include "firmware/ports/linux/executor_config.hpp"
#include "firmware/ports/linux/executor_loop.hpp"
#include "firmware/ports/linux/periodic_loop.hpp"

namespace hri::firmware::linux_port {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) {
  g_stop = 1;
}

struct Options {
  char host_bus[IFNAMSIZ] = {};
  char arm_bus[IFNAMSIZ] = {};
  char config[1024] = {};
  double rate_hz = 0;  // 0: from the config file or the default (250 Hz)
  double duration_s = 0;
  bool fd = false;
  int rt_priority = 80;
  bool no_mlock = false;
};

constexpr const char* kSynopsis =
    "hri-executor --host-bus IF --arm-bus IF [--rate HZ] [--config FILE] [--fd] [--duration S] "
    "[--rt-priority P] [--no-mlock]\n"
    "the joint-velocity executor: plans from the host bus, CiA 402 drives on the arm bus";

int runSocketCan(const Options& o, const ExecutorFileConfig& fc, std::uint64_t period_us) {
  bus::SocketCanBus host, arm;
  char error[256];
  if (!host.open(o.host_bus, o.fd, error, sizeof error)) {
    std::fprintf(stderr, "hri-executor: host bus: %s\n", error);
    return 1;
  }
  const bool shared = std::strcmp(o.arm_bus, o.host_bus) == 0;
  if (!shared && !arm.open(o.arm_bus, o.fd, error, sizeof error)) {
    std::fprintf(stderr, "hri-executor: arm bus: %s\n", error);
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
  std::printf("hri-executor: %s\n", rt.message);
  std::printf("hri-executor: running at %.0f Hz on host bus %s, arm bus %s\n", 1e6 / period_us,
              o.host_bus, o.arm_bus);
  std::fflush(stdout);
  const auto cycles = o.duration_s > 0
                          ? static_cast<std::uint64_t>(std::llround(o.duration_s * 1e6 / period_us))
                          : 0;
  g_stop = 0;
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
  const JitterStats stats = runPeriodic(period_us, cycles, [&](std::uint64_t now) {
    loop.cycle(now);
    return g_stop == 0;
  });
  char summary[200];
  std::printf("hri-executor: %s\n", stats.summary(summary, sizeof summary));
  loop.printCounters(stdout);
  std::fflush(stdout);
  return 0;
}

}  // namespace

int runExecutorMain(int argc, char** argv) {
  Options o;
  FlagSpec flags[] = {
      FlagSpec::string("--host-bus", "IF", o.host_bus,
                       "SocketCAN interface carrying plans (e.g. can0)"),
      FlagSpec::string("--arm-bus", "IF", o.arm_bus,
                       "SocketCAN interface of the drives (may equal --host-bus)"),
      FlagSpec::real("--rate", "HZ", &o.rate_hz, 1, 10000,
                     "executor / bus cycle rate in Hz (default 250 or the config file's)"),
      FlagSpec::string("--config", "FILE", o.config, "key = value configuration file"),
      FlagSpec::real("--duration", "S", &o.duration_s, 0, 1e7,
                     "stop after this many seconds (default: until SIGTERM / SIGINT)"),
      FlagSpec::toggle("--fd", &o.fd, "use CAN FD frames"),
      FlagSpec::whole("--rt-priority", "P", &o.rt_priority, 0, 99,
                      "SCHED_FIFO priority, 0 = do not ask (default 80)"),
      FlagSpec::toggle("--no-mlock", &o.no_mlock, "do not lock memory"),
      FlagSpec::removed("--bus",
                        "the in-process loopback mode is the program hri-executor-loopback; "
                        "hri-executor runs on SocketCAN interfaces (--host-bus, --arm-bus)"),
      FlagSpec::removed("--log",
                        "candump logs are a feature of hri-executor-loopback; on "
                        "SocketCAN use candump -L"),
  };
  constexpr std::size_t kFlags = sizeof flags / sizeof flags[0];
  const int code = parseFlagsOrExitCode("hri-executor", kSynopsis, argc, argv, flags, kFlags);
  if (code >= 0) return code;
  char error[512];
  if (o.host_bus[0] == '\0' || o.arm_bus[0] == '\0') {
    std::fprintf(stderr,
                 "hri-executor: give --host-bus IF and --arm-bus IF (the in-process loopback "
                 "mode is the program hri-executor-loopback)\n");
    return 2;
  }
  ExecutorFileConfig fc;
  if (o.config[0] != '\0' && !loadExecutorConfig(o.config, fc, error, sizeof error)) {
    std::fprintf(stderr, "hri-executor: %s\n", error);
    return 2;
  }
  if (o.rate_hz > 0) fc.rate_hz = o.rate_hz;
  const auto period_us = static_cast<std::uint64_t>(std::llround(1e6 / fc.rate_hz));
  return runSocketCan(o, fc, period_us);
}

}  // namespace hri::firmware::linux_port
