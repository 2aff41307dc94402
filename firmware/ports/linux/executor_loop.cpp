#include "ports/linux/executor_loop.hpp"

namespace hri::firmware::linux_port {

bool ExecutorLoop::init(const ExecutorNodeConfig& config, bus::CanBus& host, bus::CanBus* arm,
                        std::uint64_t now_us) {
  host_ = &host;
  shared_ = arm == nullptr;
  arm_ = shared_ ? &host : arm;
  return node_.init(config, now_us);
}

void ExecutorLoop::cycle(std::uint64_t now_us) {
  protocol::CanFrame f;
  while (host_->receive(f, 0) == bus::BusStatus::kOk) {
    node_.onHostFrame(f, now_us);
    if (shared_) node_.onArmFrame(f, now_us);
  }
  if (!shared_) {
    while (arm_->receive(f, 0) == bus::BusStatus::kOk) node_.onArmFrame(f, now_us);
  }
  node_.step(now_us, arm_tx_, host_tx_);
  while (arm_tx_.pop(f)) send_errors_ += arm_->send(f) != bus::BusStatus::kOk;
  while (host_tx_.pop(f)) send_errors_ += host_->send(f) != bus::BusStatus::kOk;
}

void ExecutorLoop::printCounters(std::FILE* out) const {
  const ExecutorNodeCounters& n = node_.counters();
  const ExecutorCounters& e = node_.executor().counters();
  const protocol::ReassemblyCounters& r = node_.reassembler().counters();
  std::fprintf(out,
               "hri-executor counters: host_frames %u plans_received %u accepted %u rejected %u "
               "plan_crc_errors %u plan_format_errors %u plan_payload_errors %u "
               "plan_conflicts %u plans_completed %u plan_loss %u drive_faults %u "
               "heartbeat_losses %u emcy_sent %u quick_stop %d mode %s send_errors %llu\n",
               n.host_frames, n.plans_received, e.accepted, n.plans_rejected, r.crc_errors,
               r.format_errors, r.payload_errors, r.conflicts, e.plans_completed, e.plan_loss,
               e.drive_faults, e.heartbeat_losses, n.emcy_sent,
               node_.lastOutput().quick_stop ? 1 : 0, toString(node_.lastOutput().mode),
               static_cast<unsigned long long>(send_errors_));
  for (int v = 1; v < static_cast<int>(PlanVerdict::kCount); ++v) {
    if (e.rejected[v] != 0) {
      std::fprintf(out, "hri-executor: rejected %u plans: %s\n", e.rejected[v],
                   toString(static_cast<PlanVerdict>(v)));
    }
  }
}

}  // namespace hri::firmware::linux_port
