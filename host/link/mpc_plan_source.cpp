#include "link/mpc_plan_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "planning/behaviour.hpp"
#include "prediction/predictor_factory.hpp"
#include "robot/panda.hpp"

namespace hri::link {

MpcPlanSource::MpcPlanSource() = default;
MpcPlanSource::~MpcPlanSource() = default;

bool MpcPlanSource::init(const sim::SimConfig& config, const std::string& scenario,
                         std::string& error) {
  cfg_ = config;
  robot::RobotDescription d;
  std::string why;
  if (!robot::panda::loadDescription(d, &why) || !kin_.init(d, &why)) {
    error = "cannot load the Panda model: " + why;
    return false;
  }
  if (cfg_.task.poses.size() < 2) {
    error = "the task needs at least two poses";
    return false;
  }
  if (!planning::validateBehaviour(cfg_.behaviour, why)) {
    error = "behaviour " + cfg_.behaviour.id + ": " + why;
    return false;
  }
  sim::Workspace ws;
  ws.pick = kin_.endEffector(cfg_.task.poses[0]);
  ws.place = kin_.endEffector(cfg_.task.poses[1]);
  ws.middle = kin_.endEffector(0.5 * (cfg_.task.poses[0] + cfg_.task.poses[1]));
  sim::ScenarioOptions so;
  so.seed = cfg_.seed;
  scenario_ = sim::makeScenario(scenario, ws, so, error);
  if (!scenario_) return false;
  // The model file carries every predictor's validated error bound, so it is always loaded.
  const std::string path = cfg_.weights_path.empty() ? std::string(HRI_SOURCE_DIR) + "/" +
                                                           prediction::kShippedWeightsRelativePath
                                                     : cfg_.weights_path;
  const prediction::lstm::LoadResult lr = prediction::lstm::loadModelFile(path, &model_);
  if (!lr.ok) {
    error = lr.error;
    return false;
  }
  predictor_ = prediction::makePredictor(cfg_.predictor, &model_, &why);
  if (!predictor_) {
    error = why;
    return false;
  }
  planner_ = std::make_unique<planning::MotionPlanner>(kin_, cfg_.planner);
  const planning::MpcBounds bounds = sim::mpcBoundsFor(cfg_, kin_.limits());
  planner_->setBounds(bounds);
  d_safe_ = bounds.d_safe;
  {  // One throw-away cycle, so that the first real one is not slowed by cold caches and pages.
    planning::TaskReference warm;
    planning::JointState rest;
    rest.q = cfg_.task.poses[0];
    warm.init(cfg_.task, 0.0, rest.q);
    planning::JointTrajectory traj;
    planner_->plan(0.0, rest, warm, planning::HandForecast{}, traj);
    planner_->reset();
  }
  rng_.seed(cfg_.seed * 7919u + 17u);
  noise_ = std::normal_distribution<double>(0.0, cfg_.observation_noise_m);
  cycles_.reserve(static_cast<std::size_t>(cfg_.duration_s * 10 + 64));
  return true;
}

void MpcPlanSource::observeUntil(double t) {
  const double period = 1.0 / cfg_.camera_rate_hz;
  while (next_obs_ <= t + 1e-9) {
    Eigen::Vector3d p;
    const bool present = scenario_->position(next_obs_, p);
    if (present) p += Eigen::Vector3d(noise_(rng_), noise_(rng_), noise_(rng_));
    predictor_->observe(next_obs_, p, present);
    last_valid_ = present;
    if (present) last_obs_ = p;
    next_obs_ += period;
  }
}

planning::HandForecast MpcPlanSource::forecast() {
  // The same inflation as hri sim.
  if (!last_valid_) return {};
  return sim::inflatedHandForecast(*predictor_, last_obs_, cfg_.hand_radius_m,
                                   1.0 / cfg_.camera_rate_hz, planner_->settings().mpc.dt,
                                   planner_->settings().mpc.horizon, pred_.data());
}

bool MpcPlanSource::nextPlan(const transport::PlanRequest& req, JointPlan& out) {
  if (!planner_) return false;
  if (!started_) {
    if (!measured_valid_) return false;  // no feedback yet: nothing to plan from
    started_ = true;
    t0_us_ = req.now_us;
    task_.init(cfg_.task, 0.0, measured_.q);
    predictor_->reset();
  }
  const double t_now = scenarioTime(req.now_us);
  const double t_start = scenarioTime(req.start_us);
  observeUntil(t_now);
  planning::JointState start;
  if (req.base != nullptr) {  // the acknowledged plan, where it will be at the new start
    const JointReference r = req.base->sample(req.start_us);
    start.q = r.q;
    start.qd = req.start_us >= req.base->plan.endTimeUs() ? JointVector::Zero() : r.qd;
  } else {
    start.q = measured_.q;  // at rest: the executor accepts a first plan near the measured pose
    start.qd.setZero();
  }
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
  PlanCycleRecord rec;
  rec.t = t_start;
  rec.t_now = t_now;
  rec.base_id = req.base != nullptr ? req.base->plan.id : 0;
  rec.start_qd_norm = start.qd.norm();
  if (last_made_id_ != 0 && (req.base == nullptr || req.base->plan.id != last_made_id_)) {
    planner_->reset();
    ++resets_;
    rec.reset = true;
  }
  planning::JointTrajectory traj;
  const auto c0 = std::chrono::steady_clock::now();
  const planning::HandForecast hand = forecast();
  const planning::PlanCycleStats st = planner_->plan(t_start, start, task_, hand, traj);
  const auto c1 = std::chrono::steady_clock::now();
  const double dev = std::max((traj.q[0] - start.q).cwiseAbs().maxCoeff(),
                              (traj.qd[0] - start.qd).cwiseAbs().maxCoeff());
  if (!(dev <= 1e-9)) {
    traj =
        planning::brakingTrajectory(start, planner_->bounds().qdd_brake,
                                    planner_->settings().mpc.dt, planner_->settings().mpc.horizon);
    ++replaced_;
    rec.replaced = true;
  }
  rec.source = st.source;
  rec.stats = st;
  rec.hand_present = hand.present;
  rec.hand_radius_first = hand.radius[0];
  rec.hand_radius_last = hand.radius[planner_->settings().mpc.horizon];
  rec.ms = std::chrono::duration<double, std::milli>(c1 - c0).count();
  rec.from_ack = req.base != nullptr;
  cycles_.push_back(rec);
  from_ack_ += rec.from_ack;
  if (!traj.endsAtRest(1e-6)) ++not_at_rest_;
  if (st.source != planning::PlanSource::kOptimal) ++infeasible_;

  JointPlan p;
  p.id = next_id_++;
  last_made_id_ = p.id;
  cycles_.back().plan_id = p.id;
  last_start_us_ = req.start_us;
  last_lead_us_ = req.start_us > req.now_us ? req.start_us - req.now_us : 0;
  last_from_rest_ = req.base == nullptr;
  p.start_time_us = req.start_us;
  p.dt_us = static_cast<std::uint32_t>(std::llround(traj.dt * 1e6));
  p.steps = static_cast<std::uint8_t>(std::clamp(traj.steps, 1, kMaxPlanSteps));
  p.q0 = traj.q[0];
  p.qd0 = traj.qd[0];
  for (int k = 0; k < p.steps; ++k) p.u[k] = traj.u[k];
  last_end_us_ = p.endTimeUs();
  out = p;
  return true;
}

std::uint64_t MpcPlanSource::planningLatencyUs() const {
  if (latency_fixed_us_ == 0 && latency_factor_ == 0) return 0;
  const double measured_us = cycles_.empty() ? 0.0 : cycles_.back().ms * 1000.0;
  return latency_fixed_us_ +
         static_cast<std::uint64_t>(std::llround(latency_factor_ * measured_us));
}

void MpcPlanSource::beforeSend(JointPlan& plan, std::uint64_t sent_us) {
  if (cycles_.empty() || plan.id != cycles_.back().plan_id) return;
  PlanCycleRecord& rec = cycles_.back();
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
