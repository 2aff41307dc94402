#pragma once
// The real host loop of `hri run`: MpcPlanSource plans every Δt on an absolute deadline, plans go
// over CAN (HostPlanLink, plan codec), the executor's status frames say which plan it plays, and
// the next plan continues that acknowledged plan. The arm state for the safety figures comes from
// the drives' TPDOs on the arm bus. runHost() is the SocketCAN transport: a separate hri-executor
// and drives (hri-armsim or real ones) on interfaces. The in-process loopback transport (executor
// + simulated drives of hil/, real or test time) is composed in host/app (app::runLoopback) from
// the same HostSession (link/host_session.hpp).
// The host and the executor share CLOCK_MONOTONIC (plans carry start times in that time base),
// i.e. they run on the same machine (or VM).
#include <cstdint>
#include <string>
#include <vector>

#include "link/run_config.hpp"
#include "link/run_metrics.hpp"

namespace hri::link {

// p50 / p99 / max of a set of durations (ms) and how many there were.
struct LatencyFigures {
  double p50 = 0, p99 = 0, max = 0;
  int count = 0;
  static LatencyFigures of(const std::vector<double>& ms);
};

struct RunReport {
  std::string error;  // non-empty: did not run; error_code says why (2 bad input, 1 failure)
  int error_code = 0;
  std::string transport, bus, arm_bus, behaviour, scenario, predictor, trigger;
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
  // Camera frame time stamp -> the executor accepts the first plan made with that frame: exact
  // on the loopback (in-process executor), else the host seeing the acknowledgement in a status
  // frame (an upper bound: + status period and host tick). The stages: frame -> that plan sent
  // (waiting for the trigger, perception, forecast, planes + MPC), -> accepted (transfer,
  // executor intake), -> acknowledgement seen by the host; detect: reading + perceiving a frame.
  LatencyFigures frame_to_send, frame_to_accept, frame_to_ack, detect;
  double frame_to_plan_p50_ms = 0, frame_to_plan_p99_ms = 0, frame_to_plan_max_ms = 0;
  int frame_to_plan_frames = 0;
  int camera_frames_read = 0, camera_frames_dropped = 0;  // dropped: superseded, never perceived
  bool passed() const;
};

RunReport runHost(const RunConfig& config);
std::string writeRunReport(const std::string& path, const RunReport& r);  // "" or an error
void printRunReport(const RunReport& r);

}  // namespace hri::link
