#include "firmware/core/emcy_producer.hpp"

#include <hri/protocol/executor_messages.hpp>

namespace hri::firmware {

void EmcyProducer::init(const EmcyProducerConfig& config, std::uint8_t node) {
  *this = EmcyProducer{};
  cfg_ = config;
  node_ = node;
}

void EmcyProducer::raise(const canopen::Emcy& e) {
  // Newest first: merge into a waiting EMCY of the same code unless a reset lies in between.
  for (std::size_t k = size_; k-- > 0;) {
    canopen::Emcy& w = fifo_[(head_ + k) % kCapacity];
    if (w.error_code == e.error_code) {
      w = e;
      ++counters_.merged;
      return;
    }
    if (w.error_code == protocol::kEmcyErrorReset) break;
  }
  if (size_ == kCapacity) {
    ++counters_.overflows;
    return;
  }
  fifo_[(head_ + size_) % kCapacity] = e;
  ++size_;
}

bool EmcyProducer::process(std::uint64_t now_us, protocol::CanFrame& out) {
  if (size_ == 0) return false;
  const std::uint64_t inhibit_us = std::uint64_t{cfg_.inhibit_100us} * 100;
  if (sent_any_ && now_us < last_sent_us_ + inhibit_us) return false;
  out = canopen::makeEmcy(node_, fifo_[head_]);
  head_ = (head_ + 1) % kCapacity;
  --size_;
  sent_any_ = true;
  last_sent_us_ = now_us;
  ++counters_.sent;
  return true;
}

}  // namespace hri::firmware
