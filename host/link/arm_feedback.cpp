#include "link/arm_feedback.hpp"

#include <hri/protocol/canopen.hpp>
#include <hri/protocol/plan_codec.hpp>

namespace hri::link {

bool ArmFeedback::onFrame(const protocol::CanFrame& f, std::uint64_t now_us) {
  std::uint8_t node = 0;
  canopen::DriveTpdo1 t1;
  std::int32_t v = 0;
  if (canopen::parseTpdo1(f, node, t1)) {
    const int j = node - first_node_;
    if (j < 0 || j >= kNumJoints) return false;
    q_[j] = t1.position * protocol::kPositionLsb;
    statusword_[j] = t1.statusword;
    seen_q_ |= static_cast<std::uint8_t>(1u << j);
  } else if (canopen::parseTpdo2(f, node, v)) {
    const int j = node - first_node_;
    if (j < 0 || j >= kNumJoints) return false;
    qd_[j] = v * protocol::kVelocityLsb;
    seen_qd_ |= static_cast<std::uint8_t>(1u << j);
  } else {
    return false;
  }
  last_us_ = now_us;
  ++frames_;
  return true;
}

int ArmFeedback::drain(bus::CanBus& bus, std::uint64_t now_us) {
  protocol::CanFrame f;
  int n = 0;
  while (bus.receive(f, 0) == bus::BusStatus::kOk) n += onFrame(f, now_us);
  return n;
}

const bus::CanFilter* ArmFeedback::filters(std::size_t& n) {
  static const bus::CanFilter kFilters[] = {{canopen::kTpdo1Base, 0x780},
                                            {canopen::kTpdo2Base, 0x780}};
  n = 2;
  return kFilters;
}

}  // namespace hri::link
