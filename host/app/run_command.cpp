// hri run: the real host loop. The planner plans every Δt on an absolute deadline, sends each plan
// over CAN to the executor, plans from the plan the executor acknowledged, and reports the
// robot-hand clearance computed from the drives' measured joint positions.
#include <cmath>
#include <cstdio>
#include <string>

#include "app/cli_parse.hpp"
#include "app/loopback_run.hpp"
#include "app/sim_options.hpp"
#include "cli/output_paths.hpp"
#include "link/host_run.hpp"

namespace hri::app {

int runRun(int argc, char** argv) {
  CLI::App cli{
      "Run the host loop over CAN: planner -> plans on the bus -> hri-executor -> drives; the "
      "human is a simulated hand scenario",
      "hri run"};
  SimOptions o;
  addSimOptions(cli, o);
  link::RunConfig rc;
  std::string report;
  double lead_ms = rc.lead_us / 1000.0, wait_s = rc.wait_executor_s;
  cli.add_option("--bus", rc.bus,
                 "SocketCAN interface carrying plans and executor status (e.g. vcan0), or "
                 "'loopback' (executor and simulated drives in this process)")
      ->required();
  cli.add_option("--arm-bus", rc.arm_bus,
                 "SocketCAN interface of the drives, read for the measured arm state (default: "
                 "--bus)");
  bool fast = false;
  cli.add_flag("--fast", fast, "loopback: test time, as fast as possible (default: real time)");
  cli.add_option("--lead-ms", lead_ms, "a plan starts this long after its planning deadline")
      ->check(hri::cli::inRange(1.0, 90.0))
      ->capture_default_str();
  cli.add_option("--wait-executor", wait_s, "seconds to wait for the executor and drives")
      ->check(hri::cli::inRange(0.1, 600.0))
      ->capture_default_str();
  cli.add_option("--log", rc.log_path, "candump log of the frames the host sees (loopback: all)");
  cli.add_option("--report", report, "write the JSON report here");
  cli.add_option("--trace", rc.trace_path,
                 "write a per-cycle planner trace (CSV: plan start vs send time, acknowledged "
                 "plan planned from, q̇ norm, MPC status, iterations, planes, planning time)");
  cli.add_option("--plan-latency-ms", rc.plan_latency_ms,
                 "testing, loopback: send each plan this long after its deadline (a slow host)")
      ->check(hri::cli::inRange(0.0, 2000.0));
  cli.add_option("--plan-latency-factor", rc.plan_latency_factor,
                 "testing, loopback: add this many times the measured planning time (the "
                 "emulated VM is about 100x slower)")
      ->check(hri::cli::inRange(0.0, 10000.0));
  cli.add_option("--host-drop-rate", rc.host_drop_rate,
                 "testing, loopback: fraction of host-bus frames lost (0..0.9)");
  cli.add_option("--plan-resend", rc.plan_resend,
                 "resend missing plan frames the executor reports, at most this many times a "
                 "plan's frame count per plan (0..4; 0: send each plan once, no resend)")
      ->capture_default_str();
  double log_epoch_s = -1;
  cli.add_option("--log-epoch", log_epoch_s,
                 "candump --log: epoch seconds stamped on the first frame (default: the wall "
                 "clock, as candump -l)");
  if (auto code = parseOrExit(cli, argc, argv)) return *code;
  if (badOutputPath("hri run",
                    {checkOutputFile("--log", rc.log_path), checkOutputFile("--report", report),
                     checkOutputFile("--trace", rc.trace_path)})) {
    return kExitBadInput;
  }
  // Written so that NaN fails them too.
  if (!(rc.host_drop_rate >= 0 && rc.host_drop_rate <= 0.9)) {
    std::fprintf(stderr, "hri run: error: --host-drop-rate must be in 0..0.9\n");
    return kExitBadInput;
  }
  if (!(rc.plan_resend >= 0 && rc.plan_resend <= 4)) {
    std::fprintf(stderr, "hri run: error: --plan-resend must be in 0..4\n");
    return kExitBadInput;
  }
  if (log_epoch_s != -1) {
    if (!(log_epoch_s >= 0 && log_epoch_s < 4e9)) {
      std::fprintf(stderr, "hri run: error: --log-epoch must be in 0..4e9 seconds\n");
      return kExitBadInput;
    }
    rc.log_epoch_us = static_cast<std::int64_t>(std::llround(log_epoch_s * 1e6));
  }
  if (rc.bus != "loopback" && rc.host_drop_rate > 0) {
    std::fprintf(stderr, "hri run: error: --host-drop-rate needs --bus loopback\n");
    return kExitBadInput;
  }
  rc.real_time = !fast;
  if (!rc.real_time && rc.bus != "loopback") {
    std::fprintf(stderr, "hri run: error: --fast needs --bus loopback\n");
    return kExitBadInput;
  }
  if (rc.bus != "loopback" && (rc.plan_latency_ms > 0 || rc.plan_latency_factor > 0)) {
    std::fprintf(stderr,
                 "hri run: error: --plan-latency-ms/--plan-latency-factor need --bus loopback\n");
    return kExitBadInput;
  }
  if (rc.bus == "loopback" && !rc.arm_bus.empty()) {
    std::fprintf(stderr, "hri run: error: --arm-bus is for SocketCAN interfaces only\n");
    return kExitBadInput;
  }
  std::string error;
  sim::SimConfig sc;
  if (!makeSimConfig(o, sc, error)) {
    std::fprintf(stderr, "hri run: error: %s\n", error.c_str());
    return kExitBadInput;
  }
  rc.pipeline = sc;  // the pipeline part of the simulator's configuration
  rc.hand.camera = sc.camera;
  rc.hand.calib = sc.calib;
  rc.hand.scenario = o.scenario;
  rc.hand.perception = sc.perception;
  rc.hand.noise_m = sc.observation_noise_m;
  rc.hand.seed = sc.seed;
  rc.duration_s = sc.duration_s;
  rc.lead_us = static_cast<std::uint32_t>(lead_ms * 1000.0);
  rc.wait_executor_s = wait_s;
  std::printf("hri run: bus %s, behaviour %s, scenario %s, %.1f s, predictor %s, %s trigger%s\n",
              rc.bus.c_str(), rc.pipeline.behaviour.id.c_str(),
              (rc.hand.camera.empty() ? rc.hand.scenario : rc.hand.camera).c_str(), rc.duration_s,
              rc.pipeline.predictor.c_str(), pipeline::toString(rc.pipeline.trigger),
              rc.bus == "loopback" ? (rc.real_time ? ", real time" : ", test time") : "");
  std::fflush(stdout);
  const link::RunReport r = rc.bus == "loopback" ? runLoopback(rc) : link::runHost(rc);
  if (!r.error.empty()) {
    std::fprintf(stderr, "hri run: error: %s\n", r.error.c_str());
    return r.error_code == kExitBadInput ? kExitBadInput : kExitFailed;
  }
  link::printRunReport(r);
  if (!report.empty()) {
    const std::string err = link::writeRunReport(report, r);
    if (!err.empty()) {
      std::fprintf(stderr, "hri run: error: %s\n", err.c_str());
      return kExitBadInput;
    }
    std::printf("wrote %s\n", report.c_str());
  }
  if (r.plansLostBeyondLimit()) {
    std::fprintf(stderr,
                 "hri run: plans are being lost: %d of %d plans never reached the executor whole "
                 "(%.1f%%, limit %.0f%%)\n",
                 r.plans_lost, r.plans_sent, 100.0 * r.plans_lost / r.plans_sent,
                 100 * link::kMaxLostPlanFraction);
  }
  std::printf("hri run: %s\n", r.passed() ? "PASS" : "FAIL");
  return r.passed() ? kExitOk : kExitFailed;
}

}  // namespace hri::app
