#pragma once
// LoopbackBus: an in-process CAN bus for tests and the loopback mode of the programs. Every port
// receives what the other ports send (not its own frames, like CAN_RAW by default), after a
// delay measured in the bus's own time (setTime), so runs are deterministic and can go faster
// than real time. Faults are injected per transmitted frame from a seeded generator: drop,
// delay, reorder (a frame held back so that later ones overtake it), duplicate, bit corruption,
// bus-off. Queues are preallocated: sending and receiving allocate nothing after construction.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <hri/transport/can_bus.hpp>
#include "candump/candump_log.hpp"

namespace hri::bus {

struct FaultInjection {
  double drop_rate = 0;       // probability a frame is lost for every receiver
  double duplicate_rate = 0;  // probability it is delivered twice
  double corrupt_rate = 0;    // probability one data bit is flipped (beyond CAN's own CRC)
  double reorder_rate = 0;    // probability it is held back by reorder_delay_us
  std::uint32_t delay_us = 0;
  std::uint32_t reorder_delay_us = 500;
  std::uint64_t seed = 1;
};

struct LoopbackStats {
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t reordered = 0;
  std::uint64_t overflows = 0;
  std::uint64_t bus_off_rejects = 0;
};

class LoopbackBus {
 public:
  class Port;
  explicit LoopbackBus(std::string name = "lo0", std::size_t queue_capacity = 4096);
  ~LoopbackBus();
  Port& addPort();
  void setTime(std::uint64_t now_us) { now_us_ = now_us; }
  std::uint64_t now() const { return now_us_; }
  void setFaults(const FaultInjection& f);
  void setBusOff(bool off) { bus_off_ = off; }
  bool busOff() const { return bus_off_; }
  void setLog(CandumpWriter* log) { log_ = log; }
  const LoopbackStats& stats() const { return stats_; }
  const std::string& name() const { return name_; }

 private:
  friend class Port;
  BusStatus transmit(Port* from, const CanFrame& f);
  double uniform();

  std::string name_;
  std::size_t capacity_;
  std::vector<std::unique_ptr<Port>> ports_;
  std::uint64_t now_us_ = 0;
  FaultInjection faults_{};
  std::uint64_t rng_ = 1;
  std::uint64_t seq_ = 0;
  bool bus_off_ = false;
  CandumpWriter* log_ = nullptr;
  LoopbackStats stats_{};
};

class LoopbackBus::Port final : public CanBus {
 public:
  Port(LoopbackBus& bus, std::size_t capacity);
  BusStatus send(const CanFrame& f) override;
  BusStatus receive(CanFrame& f, std::int64_t timeout_us) override;
  bool setFilters(const CanFilter* filters, std::size_t n) override;
  const char* name() const override { return bus_.name_.c_str(); }
  std::size_t pending() const { return queue_.size(); }

 private:
  friend class LoopbackBus;
  struct Entry {
    std::uint64_t due_us;
    std::uint64_t seq;
    CanFrame frame;
  };
  bool enqueue(const CanFrame& f, std::uint64_t due, std::uint64_t seq);

  LoopbackBus& bus_;
  std::size_t capacity_;
  std::vector<Entry> queue_;  // min-heap on (due, seq), capacity reserved
  CanFilter filters_[16];
  std::size_t n_filters_ = 0;
};

}  // namespace hri::bus
