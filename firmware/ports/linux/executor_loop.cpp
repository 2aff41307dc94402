#include "firmware/ports/linux/executor_loop.hpp"

namespace hri::firmware::linux_port {

bool ExecutorLoop::init(const ExecutorNodeConfig& config, bus::CanBus& host, bus::CanBus* arm,
                        std::uint64_t now_us) {
  host_ = &host;
  arm_ = arm;
  return node_.init(config, now_us);
}

void ExecutorLoop::cycle(std::uint64_t now_us) {
  send_errors_ += runBusCycle(node_, *host_, arm_, now_us, queues_);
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
