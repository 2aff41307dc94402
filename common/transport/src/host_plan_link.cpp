#include <hri/transport/host_plan_link.hpp>

#include <hri/protocol/canopen.hpp>

namespace hri::transport {

HostPlanLink::HostPlanLink(bus::CanBus& bus, const HostPlanLinkConfig& config)
    : bus_(bus), cfg_(config) {
  if (cfg_.copies < 1) cfg_.copies = 1;
}

void HostPlanLink::poll() {
  protocol::CanFrame f;
  protocol::PlanTransferReport latest;  // only the newest report of this poll is acted on
  bool have_report = false;
  while (bus_.receive(f, 0) == bus::BusStatus::kOk) {
    protocol::ExecutorStatus s;
    std::uint8_t node;
    canopen::Emcy e;
    protocol::PlanTransferReport r;
    if (protocol::parseExecutorStatus(f, s)) {
      status_ = s;
      have_status_ = true;
      for (std::size_t i = 0; i < history_.size(); ++i) {
        if (used_[i] && static_cast<std::uint16_t>(history_[i].plan.id) == s.last_plan_id) {
          markDelivered(i);
        }
      }
    } else if (protocol::parsePlanTransferReport(f, r)) {
      ++reports_;
      for (std::size_t i = 0; i < history_.size(); ++i) {
        if (r.complete && used_[i] && base_[i] == r.base) markDelivered(i);
      }
      if (used_[current_] && r.base == base_[current_]) {
        latest = r;
        have_report = true;
      }
    } else if (canopen::parseEmcy(f, node, e) && node == protocol::kExecutorNode) {
      if (e.error_code == protocol::kEmcyErrorReset) {
        ++emcy_resets_;
      } else {
        ++emcy_;
        last_emcy_ = e.error_code;
      }
    }
  }
  if (have_report && !latest.complete && !delivered_slot_[current_]) resendMissing(latest);
}

void HostPlanLink::markDelivered(std::size_t slot) {
  if (delivered_slot_[slot]) return;
  delivered_slot_[slot] = true;
  ++delivered_;
}

void HostPlanLink::resendMissing(const protocol::PlanTransferReport& r) {
  // Only frames the report describes (32 from its first missing one); later ones next round.
  const std::size_t end = r.first + 32u < frames_.count ? r.first + 32u : frames_.count;
  for (std::size_t i = r.first; i < end && resend_left_ > 0; ++i) {
    if (r.has(i)) continue;
    if (bus_.send(frames_.frames[i]) != bus::BusStatus::kOk) ++send_errors_;
    ++frames_resent_;
    --resend_left_;
  }
}

protocol::EncodeStatus HostPlanLink::sendPlan(const JointPlan& plan) {
  PlanTrajectory& slot = history_[next_slot_];
  const protocol::EncodeStatus st =
      protocol::encodePlan(plan, cfg_.format, counter_, frames_, &slot.plan);
  if (st != protocol::EncodeStatus::kOk) return st;
  slot.rebuild();
  used_[next_slot_] = true;
  delivered_slot_[next_slot_] = false;
  base_[next_slot_] = counter_;
  current_ = next_slot_;
  resend_left_ = cfg_.resend_budget > 0
                     ? static_cast<std::uint32_t>(cfg_.resend_budget * frames_.count + 0.5)
                     : 0;
  next_slot_ = (next_slot_ + 1) % history_.size();
  counter_ = static_cast<std::uint8_t>(counter_ + frames_.count);
  for (int c = 0; c < cfg_.copies; ++c) {
    for (std::size_t i = 0; i < frames_.count; ++i) {
      if (bus_.send(frames_.frames[i]) != bus::BusStatus::kOk) ++send_errors_;
    }
  }
  ++sent_;
  return st;
}

bool HostPlanLink::sendResetFaults() {
  return bus_.send(protocol::makeExecutorCommand(protocol::ExecutorCommand::kResetFaults,
                                                 command_counter_++)) == bus::BusStatus::kOk;
}

const PlanTrajectory* HostPlanLink::ackedPlan() const {
  if (!have_status_) return nullptr;
  const PlanTrajectory* best = nullptr;
  for (std::size_t i = 0; i < history_.size(); ++i) {
    if (used_[i] && static_cast<std::uint16_t>(history_[i].plan.id) == status_.last_plan_id) {
      if (best == nullptr || history_[i].plan.id > best->plan.id) best = &history_[i];
    }
  }
  return best;
}

}  // namespace hri::transport
