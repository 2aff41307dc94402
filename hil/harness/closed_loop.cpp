#include "hil/harness/closed_loop.hpp"

namespace hri::harness {

ClosedLoop::ClosedLoop(const ClosedLoopConfig& config, PlanSource& source)
    : cfg_(config),
      source_(source),
      host_bus_("host0"),
      arm_bus_("arm0"),
      host_side_(host_bus_.addPort()),
      exec_host_side_(host_bus_.addPort()),
      exec_arm_side_(arm_bus_.addPort()),
      arm_side_(arm_bus_.addPort()),
      link_(host_side_, config.link) {
  if (!cfg_.log_path.empty()) {
    log_ = std::make_unique<bus::CandumpWriter>();
    if (cfg_.log_epoch_us >= 0)
      log_->setFirstFrameEpoch(static_cast<std::uint64_t>(cfg_.log_epoch_us));
    if (log_->open(cfg_.log_path)) {
      host_bus_.setLog(log_.get());
      arm_bus_.setLog(log_.get());
    }
  }
  host_bus_.setFaults(cfg_.host_faults);
  arm_bus_.setFaults(cfg_.arm_faults);
  now_ = cfg_.t0_us;
  host_bus_.setTime(now_);
  arm_bus_.setTime(now_);
  node_.init(cfg_.node, now_);
  arm_.init(cfg_.arm, arm_side_, now_, cfg_.dynamics);
}

void ClosedLoop::hostCycle() {
  link_.poll();
  if (stopped_) return;
  if (!planning_ && link_.drivesEnabled()) {
    planning_ = true;
    next_plan_us_ = now_;
  }
  if (pending_) {  // a slow planner: nothing else happens on the host until the plan is out
    if (now_ < pending_send_us_) return;
    source_.beforeSend(pending_plan_, now_);
    link_.sendPlan(pending_plan_);
    pending_ = false;
    // Deadlines missed while planning are skipped (as the SocketCAN host loop does).
    while (next_plan_us_ <= now_) next_plan_us_ += cfg_.replan_us;
    return;
  }
  if (planning_ && source_.planDue(now_, now_ >= next_plan_us_)) {
    PlanRequest req;
    req.now_us = now_;
    req.start_us = now_ + cfg_.lead_us;
    req.base = link_.ackedPlan();
    JointPlan plan;
    if (!source_.nextPlan(req, plan)) {
      planning_ = false;
      stopped_ = true;
      return;
    }
    const std::uint64_t latency = source_.planningLatencyUs();
    if (latency == 0) {
      source_.beforeSend(plan, now_);
      link_.sendPlan(plan);
      while (next_plan_us_ <= now_) next_plan_us_ += cfg_.replan_us;
    } else {
      pending_plan_ = plan;
      pending_send_us_ = now_ + latency;
      pending_ = true;
    }
  }
}

void ClosedLoop::executorCycle() {
  protocol::CanFrame f;
  while (exec_host_side_.receive(f, 0) == bus::BusStatus::kOk) node_.onHostFrame(f, now_);
  while (exec_arm_side_.receive(f, 0) == bus::BusStatus::kOk) node_.onArmFrame(f, now_);
  node_.step(now_, arm_tx_, host_tx_);
  while (arm_tx_.pop(f)) exec_arm_side_.send(f);
  while (host_tx_.pop(f)) exec_host_side_.send(f);
}

void ClosedLoop::tick() {
  host_bus_.setTime(now_);
  arm_bus_.setTime(now_);
  hostCycle();
  executorCycle();
  arm_.process(now_);
  now_ += cfg_.period_us;
}

}  // namespace hri::harness
