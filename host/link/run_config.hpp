#pragma once
// What `hri run` is told: the planning pipeline, the simulated hand it plans against (a scripted
// scenario seen by an ideal camera), the buses and the host loop's timing.
#include <cstdint>
#include <string>

#include "hands/hand_input.hpp"
#include "pipeline/pipeline_config.hpp"

namespace hri::link {

struct RunConfig {
  pipeline::PipelineConfig pipeline = pipeline::defaultPipelineConfig();
  // The hand: a simulated scenario seen by a simulated camera, or a camera / recording through
  // perception (hands/hand_input.hpp; the same flags as hri sim). Its rate and first frame are
  // set from the pipeline and the run's start.
  hands::HandInputConfig hand;
  double duration_s = 20.0;                 // planning time; then settle_s more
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

}  // namespace hri::link
