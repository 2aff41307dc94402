#include "link/mpc_plan_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "planning/joint_trajectory.hpp"
#include "robot/panda.hpp"

namespace hri::link {

MpcPlanSource::MpcPlanSource() = default;
MpcPlanSource::~MpcPlanSource() = default;

bool MpcPlanSource::init(const RunConfig& config, std::string& error) {
  cfg_ = config;
  robot::RobotDescription d;
  std::string why;
  if (!robot::panda::loadDescription(d, &why) || !kin_.init(d, &why)) {
    error = "cannot load the Panda model: " + why;
    return false;
  }
  if (!pipeline_.init(cfg_.pipeline, kin_, error)) return false;
  const planning::TaskConfig& task = cfg_.pipeline.task;
  // The camera starts with the scenario (the first plan): no warm-up on the real host loop.
  hands::HandInputConfig hc = cfg_.hand;
  hc.rate_hz = cfg_.pipeline.camera_rate_hz;
  hc.first_frame_t = 0.0;
  hands::HandInput in;
  if (!hands::openHandInput(hc, hands::workspaceOf(kin_, task.poses[0], task.poses[1]), in,
                            error)) {
    return false;
  }
  truth_ = std::move(in.truth);
  camera_ = std::move(in.source);
  pipeline_.warmUp();
  // One plan per frame at most (per-frame trigger), one per Δt otherwise.
  cycles_.reserve(static_cast<std::size_t>(
      cfg_.duration_s * std::max(10.0, cfg_.pipeline.camera_rate_hz) + 64));
  const auto frames = static_cast<std::size_t>(cfg_.duration_s * cfg_.pipeline.camera_rate_hz + 64);
  frame_us_.reserve(frames);
  frame_to_send_ms_.reserve(frames);
  detect_ms_.reserve(frames);
  return true;
}

bool MpcPlanSource::nextPlan(const transport::PlanRequest& req, JointPlan& out) {
  if (!camera_) return false;
  if (!started_) {
    if (!measured_valid_) return false;  // no feedback yet: nothing to plan from
    started_ = true;
    t0_us_ = req.now_us;
    task_.init(cfg_.pipeline.task, 0.0, measured_.q);
    pipeline_.startRun();
  }
  const double t_now = scenarioTime(req.now_us);
  const double t_start = scenarioTime(req.start_us);
  readFrames(req.now_us);  // every frame up to now
  last_request_us_ = req.now_us;
  const planning::JointState start = startState(req);
  updateTask(req, t_now);
  PlanCycleRecord rec;
  rec.t = t_start;
  rec.t_now = t_now;
  rec.base_id = req.base != nullptr ? req.base->plan.id : 0;
  rec.start_qd_norm = start.qd.norm();
  if (last_made_id_ != 0 && (req.base == nullptr || req.base->plan.id != last_made_id_)) {
    pipeline_.planner().reset();
    ++resets_;
    rec.reset = true;
  }
  PlanTrajectory traj;
  const auto c0 = std::chrono::steady_clock::now();
  const planning::HandForecast hand = pipeline_.forecast();
  const planning::PlanCycleStats st = pipeline_.plan(t_start, start, task_, hand, traj);
  const auto c1 = std::chrono::steady_clock::now();
  const std::uint64_t plan_start_us = continuousStart(req, start, st, traj, rec);
  rec.ms = std::chrono::duration<double, std::milli>(c1 - c0).count();
  recordCycle(req, st, hand, traj, rec);
  out = contractPlan(req, traj, plan_start_us);
  return true;
}

planning::JointState MpcPlanSource::startState(const transport::PlanRequest& req) const {
  planning::JointState start;
  if (req.base != nullptr) {  // the acknowledged plan, where it will be at the new start
    const JointReference r = req.base->sample(req.start_us);
    start.q = r.q;
    start.qd = req.start_us >= req.base->plan.endTimeUs() ? JointVector::Zero() : r.qd;
  } else {
    start.q = measured_.q;  // at rest: the executor accepts a first plan near the measured pose
    start.qd.setZero();
  }
  return start;
}

void MpcPlanSource::updateTask(const transport::PlanRequest& req, double t_now) {
  // Task progress follows the acknowledged plan (what the planner commands and plans from); the
  // executor plays velocities open loop, so the measured pose may lag it (RunMetrics reports by
  // how much). Before any acknowledgement: the measured state.
  if (req.base != nullptr) {
    const JointReference r = req.base->sample(req.now_us);
    planning::JointState now_state;
    now_state.q = r.q;
    now_state.qd = req.now_us >= req.base->plan.endTimeUs() ? JointVector::Zero() : r.qd;
    task_.update(t_now, now_state);
  } else if (measured_valid_) {
    task_.update(t_now, measured_);
  }
}

std::uint64_t MpcPlanSource::continuousStart(const transport::PlanRequest& req,
                                             const planning::JointState& start,
                                             const planning::PlanCycleStats& st,
                                             PlanTrajectory& traj, PlanCycleRecord& rec) {
  // A continued previous plan (per-frame trigger) began before this start: it is sent with its
  // own start time, and the executor, playing it already, finds it continuous there.
  const std::uint64_t before_us =
      static_cast<std::uint64_t>(std::llround(std::max(0.0, st.started_before_s) * 1e6));
  const planning::JointState at_start = planning::stateAt(traj, st.started_before_s);
  const double dev = std::max((at_start.q - start.q).cwiseAbs().maxCoeff(),
                              (at_start.qd - start.qd).cwiseAbs().maxCoeff());
  if (!(dev <= 1e-9)) {
    traj = planning::brakingTrajectory(start, pipeline_.bounds().qdd_brake, pipeline_.dt(),
                                       pipeline_.horizon());
    ++replaced_;
    rec.replaced = true;
  }
  const std::uint64_t plan_start_us =
      rec.replaced || before_us > req.start_us ? req.start_us : req.start_us - before_us;
  rec.started_before_ms = (req.start_us - plan_start_us) * 1e-3;
  return plan_start_us;
}

void MpcPlanSource::recordCycle(const transport::PlanRequest& req,
                                const planning::PlanCycleStats& st,
                                const planning::HandForecast& hand, const PlanTrajectory& traj,
                                PlanCycleRecord& rec) {
  rec.detect_ms = pending_detect_ms_;
  pending_detect_ms_ = 0;
  rec.source = st.source;
  rec.stats = st;
  rec.hand_present = hand.present;
  rec.hand_radius_first = hand.radius[0];
  rec.hand_radius_last = hand.radius[pipeline_.horizon()];
  rec.from_ack = req.base != nullptr;
  rec.frames_used = frame_us_.size();
  cycles_.push_back(rec);
  from_ack_ += rec.from_ack;
  if (!planning::endsAtRest(traj, 1e-6)) ++not_at_rest_;
  if (st.source != planning::PlanSource::kOptimal) ++infeasible_;
}

JointPlan MpcPlanSource::contractPlan(const transport::PlanRequest& req, const PlanTrajectory& traj,
                                      std::uint64_t plan_start_us) {
  JointPlan p = traj.plan;  // the planner's plan is already the contract type
  p.id = next_id_++;
  last_made_id_ = p.id;
  cycles_.back().plan_id = p.id;
  last_start_us_ = req.start_us;
  last_lead_us_ = req.start_us > req.now_us ? req.start_us - req.now_us : 0;
  last_from_rest_ = req.base == nullptr;
  p.start_time_us = plan_start_us;
  last_end_us_ = p.endTimeUs();
  return p;
}

int MpcPlanSource::readFrames(std::uint64_t now_us) {
  if (!camera_ || !started_) return 0;
  const double t_now = scenarioTime(now_us);
  perception::HandMeasurement frame;
  int n = 0;
  const auto c0 = std::chrono::steady_clock::now();
  while (camera_->poll(t_now, frame)) {
    pipeline_.observe(frame);
    frame_us_.push_back(t0_us_ +
                        static_cast<std::uint64_t>(std::llround(std::max(0.0, frame.t) * 1e6)));
    ++n;
  }
  if (n > 0) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count();
    pending_detect_ms_ += ms;
    for (int i = 0; i < n; ++i) detect_ms_.push_back(ms / n);
  }
  return n;
}

bool MpcPlanSource::planDue(std::uint64_t now_us, bool tick_due) {
  if (cfg_.pipeline.trigger == pipeline::PlanTrigger::kTick || !started_) return tick_due;
  return readFrames(now_us) > 0 || now_us >= last_request_us_ + cfg_.replan_us;
}

std::size_t MpcPlanSource::framesUsedBy(std::uint32_t plan_id) const {
  for (auto it = cycles_.rbegin(); it != cycles_.rend(); ++it) {
    if (it->plan_id == plan_id) return it->frames_used;
  }
  return 0;
}

std::uint64_t MpcPlanSource::planningLatencyUs() const {
  if (latency_fixed_us_ == 0 && latency_factor_ == 0) return 0;
  // The host's compute for the plan just made: reading + perceiving its new frames, then
  // forecast, planes and MPC.
  const double measured_us =
      cycles_.empty() ? 0.0 : (cycles_.back().detect_ms + cycles_.back().ms) * 1000.0;
  return latency_fixed_us_ +
         static_cast<std::uint64_t>(std::llround(latency_factor_ * measured_us));
}

void MpcPlanSource::beforeSend(JointPlan& plan, std::uint64_t sent_us) {
  if (cycles_.empty() || plan.id != cycles_.back().plan_id) return;
  PlanCycleRecord& rec = cycles_.back();
  for (; frames_sent_ < std::min(rec.frames_used, frame_us_.size()); ++frames_sent_) {
    frame_to_send_ms_.push_back(
        (static_cast<double>(sent_us) - static_cast<double>(frame_us_[frames_sent_])) * 1e-3);
  }
  rec.sent_late_ms =
      (static_cast<double>(sent_us) - static_cast<double>(plan.start_time_us)) * 1e-3;
  // With no plan being played, the executor checks a new plan against the measured arm at the
  // moment it arrives; a plan from rest that arrives after its start has moved on by then and is
  // rejected, and so is the next one, planned from rest as slowly (a slow host never starts).
  // The arm is still at rest where the plan begins, so starting it later is exact.
  if (last_from_rest_ && sent_us + 1000 >= plan.start_time_us) {
    plan.start_time_us = sent_us + last_lead_us_;
    last_end_us_ = plan.endTimeUs();
    rec.retimed = true;
  }
}

std::string MpcPlanSource::writeTrace(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return "cannot write trace '" + path + "'";
  std::fprintf(
      f,
      "plan_id,t_plan_s,t_start_s,sent_minus_start_ms,base_id,reset,start_qd_norm,"
      "source,mpc_status,iterations,qp_iterations,plane_failures,avoidance_active,"
      "min_plane_margin_m,replaced_by_braking,planning_ms,hand_present,hand_radius_first_m,"
      "hand_radius_last_m,retimed,plane_reseeds\n");
  for (const PlanCycleRecord& c : cycles_) {
    std::fprintf(
        f, "%u,%.3f,%.3f,%.1f,%u,%d,%.4f,%s,%s,%d,%d,%d,%d,%.4f,%d,%.3f,%d,%.3f,%.3f,%d,%d\n",
        c.plan_id, c.t_now, c.t, c.sent_late_ms, c.base_id, c.reset ? 1 : 0, c.start_qd_norm,
        planning::toString(c.source), qp::toString(c.stats.mpc_status), c.stats.iterations,
        c.stats.qp_iterations, c.stats.plane_failures, c.stats.avoidance_active,
        c.stats.min_plane_margin, c.replaced ? 1 : 0, c.ms, c.hand_present ? 1 : 0,
        c.hand_radius_first, c.hand_radius_last, c.retimed ? 1 : 0, c.stats.plane_reseeds);
  }
  const bool ok = std::ferror(f) == 0;
  return std::fclose(f) == 0 && ok ? "" : "cannot write trace '" + path + "'";
}

}  // namespace hri::link
