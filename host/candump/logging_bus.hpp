#pragma once
// LoggingBus: a CanBus that forwards to another one and writes every frame it sends or receives
// to a candump log (the host's view of the bus, for `hri run --log`).
#include <cstdint>

#include <hri/transport/can_bus.hpp>
#include "candump/candump_log.hpp"

namespace hri::bus {

class LoggingBus final : public CanBus {
 public:
  using Clock = std::uint64_t (*)();
  LoggingBus(CanBus& inner, CandumpWriter* log, Clock clock)
      : inner_(inner), log_(log), clock_(clock) {}
  BusStatus send(const CanFrame& f) override {
    const BusStatus s = inner_.send(f);
    if (log_ && s == BusStatus::kOk) log_->write(clock_(), inner_.name(), f);
    return s;
  }
  BusStatus receive(CanFrame& f, std::int64_t timeout_us) override {
    const BusStatus s = inner_.receive(f, timeout_us);
    if (log_ && s == BusStatus::kOk) log_->write(clock_(), inner_.name(), f);
    return s;
  }
  bool setFilters(const CanFilter* filters, std::size_t n) override {
    return inner_.setFilters(filters, n);
  }
  const char* name() const override { return inner_.name(); }

 private:
  CanBus& inner_;
  CandumpWriter* log_;
  Clock clock_;
};

}  // namespace hri::bus
