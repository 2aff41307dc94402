#pragma once
// The real host loop of `hri run`: MpcPlanSource plans every Δt on an absolute deadline, plans go
// over CAN (HostPlanLink, plan codec), the executor's status frames say which plan it plays, and
// the next plan continues that acknowledged plan. The arm state for the safety figures comes from
// the drives' TPDOs on the arm bus. Two transports:
//   loopback: executor + simulated drives in this process (harness::ClosedLoop), in real time or
//             in test time (as fast as possible, deterministic);
//   SocketCAN: a separate hri-executor and drives (hri-armsim or real ones) on interfaces.
// The host and the executor share CLOCK_MONOTONIC (plans carry start times in that time base),
// i.e. they run on the same machine (or VM).
#include <cstdint>
#include <string>

#include "link/run_metrics.hpp"
#include "sim/closed_loop_sim.hpp"

namespace hri::link {

struct RunConfig {
  sim::SimConfig sim;                       // behaviour, task, predictor, duration_s, seed, ...
  std::string scenario = "intrusion";       // simulated hand
  std::string bus = "loopback";             // "loopback" or a SocketCAN interface (plans, status)
  std::string arm_bus;                      // SocketCAN: where the drive TPDOs are read ("" = bus)
  bool real_time = true;                    // loopback: paced by the clock, or test time
  std::uint32_t replan_us = 100000;         // Δt
  std::uint32_t lead_us = 20000;            // a plan starts this long after its planning deadline
  std::uint32_t tick_us = 10000;            // host loop: status / feedback poll and metrics period
  std::uint32_t executor_period_us = 4000;  // loopback executor
  double settle_s = 0.5;                    // after the last plan's end: watch the arm this long
  double wait_executor_s = 5;  // SocketCAN: wait this long for drives enabled + feedback
  double rest_speed = 5e-3;    // rad/s: "at rest"
  std::string log_path;        // candump log of the frames (loopback: both buses)
  std::string trace_path;      // per-cycle planner trace (CSV), written at the end
  // Testing (loopback only): each plan is sent this long after its planning deadline, in loop
  // time: plan_latency_ms + plan_latency_factor × the measured planning time (a slow host).
  double plan_latency_ms = 0;
  double plan_latency_factor = 0;
  // Testing (loopback only): fraction of the frames on the host bus (plans, status, reports)
  // that are lost.
  double host_drop_rate = 0;
  double plan_resend = 1.0;        // resent frames per plan <= this x its frames; 0: never
  std::int64_t log_epoch_us = -1;  // candump stamp of the first frame; < 0: the wall clock
};

// A run fails when more plans than this never reached the executor whole (docs/protocol.md).
inline constexpr double kMaxLostPlanFraction = 0.05;

struct RunReport {
  std::string error;  // non-empty: did not run; error_code says why (2 bad input, 1 failure)
  int error_code = 0;
  std::string transport, bus, arm_bus, behaviour, scenario, predictor;
  double duration_s = 0, d_safe = 0;
  int plans_sent = 0, plans_acknowledged = 0, plans_from_ack = 0, plans_not_at_rest = 0;
  int infeasible_cycles = 0, moves_completed = 0;
  int planner_resets = 0, plans_replaced_by_braking = 0;
  int plans_late = 0;  // SocketCAN: planning ended after the plan's start (sent)
  int send_errors = 0;
  int plans_lost = 0;  // sent, never confirmed whole (no "complete" report, never acknowledged)
  int plan_frames_resent = 0, plan_transfer_reports = 0;
  std::uint32_t executor_emcy = 0;
  int executor_fault_flags = 0;  // last status
  // loopback only (the executor object is in-process)
  std::int64_t executor_plans_rejected = -1, executor_plans_accepted = -1;
  std::int64_t executor_plans_late = -1;  // complete at the executor only after their start
  RunMetricsData metrics;
  bool at_rest_after_stop = false;
  double mpc_median_ms = 0, mpc_p99_ms = 0, mpc_max_ms = 0;
  std::uint64_t host_cycles = 0, host_deadline_misses = 0, host_max_lateness_us = 0;
  std::uint64_t feedback_frames = 0;
  bool plansLostBeyondLimit() const {
    return plans_sent > 0 && plans_lost > kMaxLostPlanFraction * plans_sent;
  }
  bool passed() const;
};

RunReport runHost(const RunConfig& config);
std::string writeRunReport(const std::string& path, const RunReport& r);  // "" or an error
void printRunReport(const RunReport& r);

}  // namespace hri::link
