#include "hil/bus/loopback_bus.hpp"

#include <algorithm>

namespace hri::bus {
LoopbackBus::LoopbackBus(std::string name, std::size_t queue_capacity)
    : name_(std::move(name)), capacity_(queue_capacity) {
  ports_.reserve(16);
}

LoopbackBus::~LoopbackBus() = default;

LoopbackBus::Port& LoopbackBus::addPort() {
  ports_.push_back(std::make_unique<Port>(*this, capacity_));
  return *ports_.back();
}

void LoopbackBus::setFaults(const FaultInjection& f) {
  faults_ = f;
  rng_ = f.seed == 0 ? 0x9E3779B97F4A7C15ull : f.seed;
}

double LoopbackBus::uniform() {
  // splitmix64: small, seeded, the same on every platform.
  std::uint64_t z = (rng_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

BusStatus LoopbackBus::transmit(Port* from, const CanFrame& in) {
  if (bus_off_) {
    ++stats_.bus_off_rejects;
    return BusStatus::kBusOff;
  }
  ++stats_.sent;
  CanFrame f = in;
  if (faults_.corrupt_rate > 0 && f.len > 0 && uniform() < faults_.corrupt_rate) {
    const auto bit = static_cast<std::size_t>(uniform() * f.len * 8) % (f.len * 8u);
    f.data[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    ++stats_.corrupted;
  }
  if (log_) log_->write(now_us_, name_.c_str(), f);
  if (faults_.drop_rate > 0 && uniform() < faults_.drop_rate) {
    ++stats_.dropped;
    return BusStatus::kOk;  // lost on the wire: the sender cannot tell
  }
  std::uint64_t due = now_us_ + faults_.delay_us;
  if (faults_.reorder_rate > 0 && uniform() < faults_.reorder_rate) {
    due += faults_.reorder_delay_us;
    ++stats_.reordered;
  }
  const bool dup = faults_.duplicate_rate > 0 && uniform() < faults_.duplicate_rate;
  if (dup) ++stats_.duplicated;
  const std::uint64_t seq = seq_;
  seq_ += 2;
  for (auto& p : ports_) {
    if (p.get() == from || !passes(p->filters_, p->n_filters_, f)) continue;
    if (!p->enqueue(f, due, seq)) ++stats_.overflows;
    if (dup && !p->enqueue(f, due, seq + 1)) ++stats_.overflows;
  }
  return BusStatus::kOk;
}

LoopbackBus::Port::Port(LoopbackBus& bus, std::size_t capacity) : bus_(bus), capacity_(capacity) {
  queue_.reserve(capacity);
}

namespace {
struct EntryAfter {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    return a.due_us != b.due_us ? a.due_us > b.due_us : a.seq > b.seq;
  }
};
}  // namespace

bool LoopbackBus::Port::enqueue(const CanFrame& f, std::uint64_t due, std::uint64_t seq) {
  if (queue_.size() >= capacity_) return false;
  queue_.push_back(Entry{due, seq, f});
  std::push_heap(queue_.begin(), queue_.end(), EntryAfter{});
  return true;
}

BusStatus LoopbackBus::Port::send(const CanFrame& f) {
  if (!protocol::isValidLength(f.len, f.fd)) return BusStatus::kError;
  return bus_.transmit(this, f);
}

BusStatus LoopbackBus::Port::receive(CanFrame& f, std::int64_t /*timeout_us*/) {
  if (queue_.empty() || queue_.front().due_us > bus_.now_us_) return BusStatus::kTimeout;
  std::pop_heap(queue_.begin(), queue_.end(), EntryAfter{});
  f = queue_.back().frame;
  queue_.pop_back();
  return BusStatus::kOk;
}

bool LoopbackBus::Port::setFilters(const CanFilter* filters, std::size_t n) {
  if (n > sizeof filters_ / sizeof filters_[0]) return false;
  for (std::size_t i = 0; i < n; ++i) filters_[i] = filters[i];
  n_filters_ = n;
  return true;
}

}  // namespace hri::bus
