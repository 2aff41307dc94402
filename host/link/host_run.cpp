#include "link/host_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include <hri/transport/host_plan_link.hpp>
#include <hri/transport/socketcan_bus.hpp>
#include "candump/candump_log.hpp"
#include "candump/logging_bus.hpp"
#include "link/absolute_ticker.hpp"
#include "link/host_session.hpp"
#include "pipeline/percentile.hpp"

namespace hri::link {
namespace {

// The host's two SocketCAN sockets (plans + executor status; drive TPDOs), filtered to what it
// reads, and the optional candump log of both.
struct SocketCanBuses {
  bus::SocketCanBus plan_sock, feedback_sock;
  bus::CandumpWriter log;
  bus::CandumpWriter* logp = nullptr;

  bool open(const RunConfig& cfg, RunReport& r) {
    std::string why;
    r.error_code = 2;
    if (!plan_sock.open(cfg.bus, false, &why)) {
      r.error = "bus interface '" + cfg.bus + "': " + why;
      return false;
    }
    if (!feedback_sock.open(r.arm_bus, false, &why)) {
      r.error = "arm bus interface '" + r.arm_bus + "': " + why;
      return false;
    }
    const bus::CanFilter host_filters[] = {{protocol::kExecutorStatusId, 0x7FF},
                                           {protocol::kExecutorEmcyId, 0x7FF},
                                           {protocol::kPlanTransferReportId, 0x7FF}};
    plan_sock.setFilters(host_filters, 3);
    std::size_t nf = 0;
    const bus::CanFilter* ff = ArmFeedback::filters(nf);
    feedback_sock.setFilters(ff, nf);
    if (!cfg.log_path.empty()) {
      if (!log.open(cfg.log_path)) {
        r.error = "cannot create log file '" + cfg.log_path + "'";
        return false;
      }
      if (cfg.log_epoch_us >= 0)
        log.setFirstFrameEpoch(static_cast<std::uint64_t>(cfg.log_epoch_us));
      logp = &log;
    }
    r.error_code = 0;
    return true;
  }
};

void runSocketCan(const RunConfig& cfg, HostSession& s, RunReport& r) {
  SocketCanBuses buses;
  if (!buses.open(cfg, r)) return;
  bus::LoggingBus plan_bus(buses.plan_sock, buses.logp, monotonicUs);
  bus::LoggingBus feedback_bus(buses.feedback_sock, buses.logp, monotonicUs);
  transport::HostPlanLinkConfig link_cfg;
  link_cfg.resend_budget = cfg.plan_resend;
  transport::HostPlanLink link(plan_bus, link_cfg);
  // Per frame, the loop looks for new frames every 2 ms: waiting for the host tick is a stage
  // of the reaction latency.
  const std::uint32_t tick_us = cfg.pipeline.trigger == pipeline::PlanTrigger::kFrame
                                    ? std::min<std::uint32_t>(cfg.tick_us, 2000)
                                    : cfg.tick_us;
  AbsoluteTicker ticker(tick_us);
  auto poll = [&](std::uint64_t now, bool stopped) {
    link.poll();
    s.feedback.drain(feedback_bus, now);
    s.afterFeedback(link, now, stopped);
  };
  const std::uint64_t give_up =
      monotonicUs() + static_cast<std::uint64_t>(cfg.wait_executor_s * 1e6);
  std::uint64_t now = monotonicUs();
  while (!(link.drivesEnabled() && s.feedback.complete()) && now < give_up) {
    now = ticker.wait();
    poll(now, false);
  }
  if (!link.drivesEnabled() || !s.feedback.complete()) {
    r.error = "no executor status with the drives enabled on '" + cfg.bus +
              (s.feedback.complete() ? "'" : "' and no drive feedback on '" + r.arm_bus + "'") +
              " within " + std::to_string(cfg.wait_executor_s) +
              " s (are hri-executor and the drives running?)";
    r.error_code = 1;
    return;
  }
  std::uint64_t next_plan = now;
  const bool on_tick = cfg.pipeline.trigger == pipeline::PlanTrigger::kTick;
  const std::uint64_t end = now + static_cast<std::uint64_t>(cfg.duration_s * 1e6);
  if (on_tick) {
    std::printf("hri run: drives enabled, planning on %s every %.0f ms\n", cfg.bus.c_str(),
                cfg.replan_us / 1000.0);
  } else {
    std::printf("hri run: drives enabled, planning on %s at every camera frame\n", cfg.bus.c_str());
  }
  std::fflush(stdout);
  while (now < end) {
    now = ticker.wait();
    poll(now, false);
    if (!s.source.planDue(now, now >= next_plan)) continue;
    transport::PlanRequest req;
    req.now_us = now;
    // On the tick a plan starts a lead after its deadline; per frame, a lead after now.
    req.start_us = (on_tick ? next_plan : now) + cfg.lead_us;
    req.base = link.ackedPlan();  // never an unacknowledged plan
    JointPlan plan;
    if (s.source.nextPlan(req, plan)) {
      // A plan ready only after its start is still sent (dropping it would leave the planner's
      // previous plan unacknowledged and force a reset): the executor checks continuity at the
      // plan's start and then plays it from now. Counted, as a sign that the lead is too short.
      const std::uint64_t sent = monotonicUs();
      if (sent >= req.start_us) ++s.late_plans;
      s.source.beforeSend(plan, sent);
      link.sendPlan(plan);
    }
    while (next_plan <= monotonicUs()) next_plan += cfg.replan_us;
  }
  const std::uint64_t settle_end =
      s.source.lastPlanEndUs() + 100000 + static_cast<std::uint64_t>(cfg.settle_s * 1e6);
  while (now < settle_end) {
    now = ticker.wait();
    poll(now, true);
  }
  s.finish(link, r);
  r.host_cycles = ticker.cycles();
  r.host_deadline_misses = ticker.misses();
  r.host_max_lateness_us = ticker.maxLatenessUs();
  buses.log.flush();
}

}  // namespace

LatencyFigures LatencyFigures::of(const std::vector<double>& ms) {
  LatencyFigures f;
  f.p50 = pipeline::percentile(ms, 0.5);
  f.p99 = pipeline::percentile(ms, 0.99);
  f.max = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
  f.count = static_cast<int>(ms.size());
  return f;
}

bool RunReport::passed() const {
  return error.empty() && plans_acknowledged > 0 && metrics.collisions_while_moving == 0 &&
         metrics.limit_violations == 0 && at_rest_after_stop && plans_not_at_rest == 0 &&
         !plansLostBeyondLimit();
}

RunReport runHost(const RunConfig& cfg) {
  RunReport r;
  if (cfg.bus == "loopback") {
    r.error = "the loopback transport is composed by the hri program (app::runLoopback)";
    r.error_code = 2;
    return r;
  }
  HostSession s(cfg);
  if (!s.open(r)) return r;
  runSocketCan(cfg, s, r);
  s.close(r);
  return r;
}

std::string writeRunReport(const std::string& path, const RunReport& r) {
  nlohmann::json j;
  j["transport"] = r.transport;
  j["bus"] = r.bus;
  j["arm_bus"] = r.arm_bus;
  j["behaviour"] = r.behaviour;
  j["scenario"] = r.scenario;
  j["predictor"] = r.predictor;
  j["trigger"] = r.trigger;
  j["duration_s"] = r.duration_s;
  j["d_safe_m"] = r.d_safe;
  j["plans_sent"] = r.plans_sent;
  j["plans_acknowledged"] = r.plans_acknowledged;
  j["plans_from_acknowledged"] = r.plans_from_ack;
  j["plans_not_at_rest"] = r.plans_not_at_rest;
  j["infeasible_cycles"] = r.infeasible_cycles;
  j["moves_completed"] = r.moves_completed;
  j["plans_ready_after_start"] = r.plans_late;
  j["planner_resets"] = r.planner_resets;
  j["plans_replaced_by_braking"] = r.plans_replaced_by_braking;
  j["send_errors"] = r.send_errors;
  j["plans_lost"] = r.plans_lost;
  j["plans_lost_limit_fraction"] = kMaxLostPlanFraction;
  j["plan_frames_resent"] = r.plan_frames_resent;
  j["plan_transfer_reports"] = r.plan_transfer_reports;
  j["executor_plans_late"] = r.executor_plans_late;
  j["executor_emcy"] = r.executor_emcy;
  j["executor_fault_flags"] = r.executor_fault_flags;
  j["executor_plans_accepted"] = r.executor_plans_accepted;
  j["executor_plans_rejected"] = r.executor_plans_rejected;
  const auto& m = r.metrics;
  j["min_clearance_m"] = std::isfinite(m.min_clearance_m) ? nlohmann::json(m.min_clearance_m)
                                                          : nlohmann::json(nullptr);
  j["collisions_while_moving"] = m.collisions_while_moving;
  j["contacts_at_rest"] = m.contacts_at_rest;
  j["joint_limit_violations"] = m.limit_violations;
  j["clearance_samples"] = m.samples_with_hand;
  j["max_tracking_error_rad"] = m.max_tracking_error_rad;
  j["max_speed_after_plan_end_rad_s"] = m.max_speed_after_plan_end;
  j["at_rest_after_stop"] = r.at_rest_after_stop;
  j["mpc_ms"] = {{"median", r.mpc_median_ms}, {"p99", r.mpc_p99_ms}, {"max", r.mpc_max_ms}};
  j["host_loop"] = {{"cycles", r.host_cycles},
                    {"deadline_misses", r.host_deadline_misses},
                    {"max_lateness_us", r.host_max_lateness_us}};
  j["feedback_frames"] = r.feedback_frames;
  j["frame_to_plan_ms"] = {{"p50", r.frame_to_plan_p50_ms},
                           {"p99", r.frame_to_plan_p99_ms},
                           {"max", r.frame_to_plan_max_ms},
                           {"frames", r.frame_to_plan_frames}};
  auto latency = [](const LatencyFigures& f) {
    return nlohmann::json{{"p50", f.p50}, {"p99", f.p99}, {"max", f.max}, {"count", f.count}};
  };
  j["frame_to_send_ms"] = latency(r.frame_to_send);
  j["frame_to_accept_ms"] = latency(r.frame_to_accept);
  j["frame_to_ack_ms"] = latency(r.frame_to_ack);
  j["detect_ms"] = latency(r.detect);
  j["camera_frames"] = {{"read", r.camera_frames_read}, {"dropped", r.camera_frames_dropped}};
  j["passed"] = r.passed();
  std::ofstream f(path);
  if (!f) return "cannot write report '" + path + "'";
  f << j.dump(2) << "\n";
  return f ? "" : "cannot write report '" + path + "'";
}

void printRunReport(const RunReport& r) {
  const auto& m = r.metrics;
  std::printf("%-38s %s (%s, arm bus %s)\n", "transport", r.transport.c_str(), r.bus.c_str(),
              r.arm_bus.c_str());
  std::printf("%-38s %s / %s / %s\n", "behaviour / scenario / predictor", r.behaviour.c_str(),
              r.scenario.c_str(), r.predictor.c_str());
  std::printf("%-38s %d sent, %d acknowledged, %d planned from an ack\n", "plans", r.plans_sent,
              r.plans_acknowledged, r.plans_from_ack);
  if (r.executor_plans_accepted >= 0) {
    std::printf("%-38s %lld accepted, %lld rejected\n", "executor (in-process)",
                static_cast<long long>(r.executor_plans_accepted),
                static_cast<long long>(r.executor_plans_rejected));
  }
  std::printf("%-38s %d of %d (limit %.0f%%); %d frames resent, %d transfer reports\n",
              "plans lost (never whole at executor)", r.plans_lost, r.plans_sent,
              100 * kMaxLostPlanFraction, r.plan_frames_resent, r.plan_transfer_reports);
  if (r.executor_plans_late >= 0) {
    std::printf("%-38s %lld\n", "plans complete after their start",
                static_cast<long long>(r.executor_plans_late));
  }
  std::printf("%-38s %d\n", "moves completed (pick/place)", r.moves_completed);
  std::printf("%-38s %d\n", "plans ready after their start (late)", r.plans_late);
  std::printf("%-38s %d resets, %d plans replaced by braking\n", "planner (ack was not last plan)",
              r.planner_resets, r.plans_replaced_by_braking);
  std::printf("%-38s %.3f (d_safe %.3f)\n", "min clearance, measured arm (m)",
              std::isfinite(m.min_clearance_m) ? m.min_clearance_m : -1.0, r.d_safe);
  std::printf("%-38s %d (contacts at rest %d, of %d samples)\n", "collisions while moving",
              m.collisions_while_moving, m.contacts_at_rest, m.samples_with_hand);
  std::printf("%-38s %.4f rad\n", "max |q measured - q acked plan|", m.max_tracking_error_rad);
  std::printf("%-38s %d of %d; infeasible cycles %d\n", "plans not ending at rest",
              r.plans_not_at_rest, r.plans_sent, r.infeasible_cycles);
  std::printf("%-38s %s (max %.2e rad/s over %d samples)\n", "at rest after the last plan",
              r.at_rest_after_stop ? "yes" : "NO", m.max_speed_after_plan_end,
              m.samples_after_plan_end);
  std::printf("%-38s %u EMCY, fault flags 0x%02x\n", "executor reports", r.executor_emcy,
              static_cast<unsigned>(r.executor_fault_flags));
  std::printf("%-38s %.2f / %.2f / %.2f ms\n", "MPC cycle median / p99 / max", r.mpc_median_ms,
              r.mpc_p99_ms, r.mpc_max_ms);
  std::printf("%-38s %.1f / %.1f / %.1f ms over %d frames (%s trigger)\n",
              "frame -> plan accepted p50 / p99 / max", r.frame_to_plan_p50_ms,
              r.frame_to_plan_p99_ms, r.frame_to_plan_max_ms, r.frame_to_plan_frames,
              r.trigger.c_str());
  std::printf("%-38s %.1f / %.1f / %.1f / %.1f ms\n",
              "p99 frame -> sent / accepted / acked, detect", r.frame_to_send.p99,
              r.frame_to_accept.p99, r.frame_to_ack.p99, r.detect.p99);
  if (r.camera_frames_read + r.camera_frames_dropped > 0) {
    std::printf("%-38s %d perceived, %d dropped unread (newer frames were due)\n", "camera frames",
                r.camera_frames_read, r.camera_frames_dropped);
  }
  std::printf("%-38s %llu cycles, %llu misses, max lateness %llu us\n", "host loop",
              static_cast<unsigned long long>(r.host_cycles),
              static_cast<unsigned long long>(r.host_deadline_misses),
              static_cast<unsigned long long>(r.host_max_lateness_us));
}

}  // namespace hri::link
