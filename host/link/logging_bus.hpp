#pragma once
// LoggingBus: a CanBus that forwards to another one and writes every frame it sends or receives
// to a candump log (the host's view of the bus, for `hri run --log`).
#include <cstdint>

#include "bus/can_bus.hpp"
#include "bus/candump_log.hpp"

namespace hri::link {

class LoggingBus final : public bus::CanBus {
 public:
  using Clock = std::uint64_t (*)();
  LoggingBus(bus::CanBus& inner, bus::CandumpWriter* log, Clock clock)
      : inner_(inner), log_(log), clock_(clock) {}
  bus::BusStatus send(const bus::CanFrame& f) override {
    const bus::BusStatus s = inner_.send(f);
    if (log_ && s == bus::BusStatus::kOk) log_->write(clock_(), inner_.name(), f);
    return s;
  }
  bus::BusStatus receive(bus::CanFrame& f, std::int64_t timeout_us) override {
    const bus::BusStatus s = inner_.receive(f, timeout_us);
    if (log_ && s == bus::BusStatus::kOk) log_->write(clock_(), inner_.name(), f);
    return s;
  }
  bool setFilters(const bus::CanFilter* filters, std::size_t n) override {
    return inner_.setFilters(filters, n);
  }
  const char* name() const override { return inner_.name(); }

 private:
  bus::CanBus& inner_;
  bus::CandumpWriter* log_;
  Clock clock_;
};

}  // namespace hri::link
