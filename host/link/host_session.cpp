#include "link/host_session.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pipeline/percentile.hpp"

namespace hri::link {

bool HostSession::open(RunReport& r) {
  r.transport = cfg.bus == "loopback" ? "loopback" : "socketcan";
  r.bus = cfg.bus;
  r.arm_bus = cfg.arm_bus.empty() ? cfg.bus : cfg.arm_bus;
  r.behaviour = cfg.pipeline.behaviour.id;
  r.scenario = cfg.hand.camera.empty() ? cfg.hand.scenario : cfg.hand.camera;
  r.predictor = cfg.pipeline.predictor;
  r.duration_s = cfg.duration_s;
  if (!source.init(cfg, r.error)) {
    r.error_code = 2;
    return false;
  }
  r.d_safe = source.dSafe();
  metrics =
      std::make_unique<RunMetrics>(source.kinematics(), source.truth(), cfg.pipeline.hand_radius_m);
  source.setInjectedLatency(static_cast<std::uint64_t>(std::llround(cfg.plan_latency_ms * 1e3)),
                            cfg.plan_latency_factor);
  return true;
}

void HostSession::afterFeedback(const transport::HostPlanLink& link, std::uint64_t now_us,
                                bool stopped) {
  source.setMeasured({feedback.positions(), feedback.velocities()}, feedback.complete());
  if (link.haveStatus() && link.status().last_plan_id != 0 &&
      (!have_ack || link.status().last_plan_id != last_ack)) {
    last_ack = link.status().last_plan_id;
    have_ack = true;
    ++acks;
    const std::vector<std::uint64_t>& frames = source.frameTimesUs();
    const std::size_t used = std::min(source.framesUsedBy(last_ack), frames.size());
    for (; frames_reacted < used; ++frames_reacted) {
      frame_to_plan_ms.push_back(
          (static_cast<double>(now_us) - static_cast<double>(frames[frames_reacted])) * 1e-3);
    }
  }
  if (!source.started() || !feedback.complete() || now_us < next_metric_us) return;
  next_metric_us = now_us + cfg.tick_us;
  // The drives follow the executor's command with a lag: allow 100 ms after the plan's end.
  const bool after_end = stopped && now_us >= source.lastPlanEndUs() + 100000;
  metrics->sample(source.scenarioTime(now_us), feedback.positions(), feedback.velocities(),
                  after_end);
  if (const PlanTrajectory* acked = link.ackedPlan()) {
    metrics->trackingError((acked->sample(now_us).q - feedback.positions()).cwiseAbs().maxCoeff());
  }
}

void HostSession::onAccepted(std::uint32_t id, std::uint64_t t_us) {
  const std::vector<std::uint64_t>& frames = source.frameTimesUs();
  const std::size_t used = std::min(source.framesUsedBy(id), frames.size());
  for (; frames_accepted < used; ++frames_accepted) {
    frame_to_accept_ms.push_back(
        (static_cast<double>(t_us) - static_cast<double>(frames[frames_accepted])) * 1e-3);
  }
}

void HostSession::finish(const transport::HostPlanLink& link, RunReport& r) const {
  r.plans_sent = static_cast<int>(link.plansSent());
  r.send_errors = static_cast<int>(link.sendErrors());
  r.plans_lost = static_cast<int>(link.plansSent() - link.plansDelivered());
  r.plan_frames_resent = static_cast<int>(link.framesResent());
  r.plan_transfer_reports = static_cast<int>(link.transferReports());
  r.plans_acknowledged = acks;
  r.plans_from_ack = source.plansFromAck();
  r.plans_not_at_rest = source.plansNotAtRest();
  r.infeasible_cycles = source.infeasible();
  r.moves_completed = source.movesCompleted();
  r.plans_late = late_plans;
  r.planner_resets = source.plannerResets();
  r.plans_replaced_by_braking = source.plansReplacedByBraking();
  r.executor_emcy = link.emcyCount();
  r.executor_fault_flags = link.haveStatus() ? link.status().fault_flags : 0;
  r.metrics = metrics->data();
  r.at_rest_after_stop =
      r.metrics.samples_after_plan_end > 0 && r.metrics.max_speed_after_plan_end <= cfg.rest_speed;
  std::vector<double> ms;
  for (const PlanCycleRecord& c : source.cycles()) ms.push_back(c.ms);
  r.mpc_median_ms = pipeline::percentile(ms, 0.5);
  r.mpc_p99_ms = pipeline::percentile(ms, 0.99);
  r.mpc_max_ms = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
  r.feedback_frames = feedback.frames();
  r.trigger = pipeline::toString(cfg.pipeline.trigger);
  r.frame_to_ack = LatencyFigures::of(frame_to_plan_ms);
  r.frame_to_accept = LatencyFigures::of(frame_to_accept_ms);
  r.frame_to_send = LatencyFigures::of(source.frameToSendMs());
  r.detect = LatencyFigures::of(source.detectMs());
  r.camera_frames_read = source.cameraFramesRead();
  r.camera_frames_dropped = source.cameraFramesDropped();
  // Frame -> the executor accepting: exact where known, else the host's view of the ack.
  const LatencyFigures& f = r.frame_to_accept.count > 0 ? r.frame_to_accept : r.frame_to_ack;
  r.frame_to_plan_p50_ms = f.p50;
  r.frame_to_plan_p99_ms = f.p99;
  r.frame_to_plan_max_ms = f.max;
  r.frame_to_plan_frames = f.count;
}

void HostSession::close(RunReport& r) const {
  if (cfg.trace_path.empty() || !r.error.empty()) return;
  r.error = source.writeTrace(cfg.trace_path);
  if (!r.error.empty()) r.error_code = 2;
}

}  // namespace hri::link
