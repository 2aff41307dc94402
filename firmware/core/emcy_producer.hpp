#pragma once
// EmcyProducer: the executor's CiA 301 emergency producer with an inhibit time (object 0x1015,
// units of 100 µs): two EMCYs are at least that far apart. EMCYs raised meanwhile wait in a
// small FIFO; one raised again while the same code still waits is merged into it (counted), so a
// condition that recurs every plan (0xFF02) cannot flood the bus. An "error reset" (0x0000)
// is never merged across, so the order fault -> reset -> fault is kept. Time passed in; no heap.
#include <array>
#include <cstdint>

#include <hri/protocol/canopen.hpp>

namespace hri::firmware {

struct EmcyProducerConfig {
  std::uint16_t inhibit_100us = 1000;  // 0x1015: 100 ms; 0 = no inhibit time
};

struct EmcyCounters {
  std::uint32_t sent = 0;
  std::uint32_t merged = 0;     // raised while the same code was still waiting
  std::uint32_t overflows = 0;  // FIFO full: dropped
};

class EmcyProducer {
 public:
  void init(const EmcyProducerConfig& config, std::uint8_t node);
  void raise(const canopen::Emcy& e);
  // At most one EMCY per call, when the inhibit time since the last one has passed.
  bool process(std::uint64_t now_us, protocol::CanFrame& out);
  bool pending() const { return size_ != 0; }
  const EmcyCounters& counters() const { return counters_; }

 private:
  static constexpr std::size_t kCapacity = 8;
  EmcyProducerConfig cfg_{};
  std::uint8_t node_ = 0;
  std::array<canopen::Emcy, kCapacity> fifo_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  bool sent_any_ = false;
  std::uint64_t last_sent_us_ = 0;
  EmcyCounters counters_{};
};

}  // namespace hri::firmware
