#include <hri/transport/host_plan_link.hpp>

#include <hri/protocol/canopen.hpp>

namespace hri::transport {

HostPlanLink::HostPlanLink(bus::CanBus& bus, const HostPlanLinkConfig& config)
    : bus_(bus), cfg_(config) {
  if (cfg_.copies < 1) cfg_.copies = 1;
}

void HostPlanLink::poll() {
  protocol::CanFrame f;
  while (bus_.receive(f, 0) == bus::BusStatus::kOk) {
    protocol::ExecutorStatus s;
    std::uint8_t node;
    canopen::Emcy e;
    if (protocol::parseExecutorStatus(f, s)) {
      status_ = s;
      have_status_ = true;
    } else if (canopen::parseEmcy(f, node, e) && node == protocol::kExecutorNode) {
      ++emcy_;
      last_emcy_ = e.error_code;
    }
  }
}

protocol::EncodeStatus HostPlanLink::sendPlan(const JointPlan& plan) {
  PlanTrajectory& slot = history_[next_slot_];
  const protocol::EncodeStatus st =
      protocol::encodePlan(plan, cfg_.format, counter_, frames_, &slot.plan);
  if (st != protocol::EncodeStatus::kOk) return st;
  slot.rebuild();
  used_[next_slot_] = true;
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
