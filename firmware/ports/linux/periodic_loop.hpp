#pragma once
// Linux real-time plumbing for the executor: mlockall, SCHED_FIFO when permitted, and a loop on
// an absolute deadline (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)) with wake-up latency
// statistics kept in a fixed histogram. No heap anywhere (hri-executor links no allocator).
#include <array>
#include <cstddef>
#include <cstdint>

namespace hri::firmware::linux_port {

struct RealtimeSetup {
  bool memory_locked = false;
  bool fifo = false;
  char message[256] = {};  // what was done or why not, for the user
};
// priority 0: do not ask for SCHED_FIFO.
RealtimeSetup configureRealtime(bool lock_memory, int priority);

std::uint64_t monotonicNowUs();

// Wake-up latency (actual wake-up minus deadline) in 1 µs bins up to 20 ms.
class JitterStats {
 public:
  void add(std::int64_t latency_ns, bool missed);
  double percentileUs(double p) const;
  double maxUs() const { return max_ns_ / 1000.0; }
  std::uint64_t samples() const { return n_; }
  std::uint64_t misses() const { return misses_; }
  // One line: cycles, wake-up latency p50 / p99 / max, deadline misses (truncated to size).
  const char* summary(char* buf, std::size_t size) const;

 private:
  static constexpr std::size_t kBins = 20000;
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t n_ = 0;
  std::uint64_t misses_ = 0;
  std::int64_t max_ns_ = 0;
};

// Calls body(now_us) every period on absolute deadlines until it returns false or `cycles`
// cycles ran (0 = unbounded). A cycle whose body ends after the next deadline is a miss; the
// loop then skips to the next future deadline instead of bursting.
template <class Body>
JitterStats runPeriodic(std::uint64_t period_us, std::uint64_t cycles, Body&& body);

namespace detail {
void sleepUntilNs(std::int64_t deadline_ns);
std::int64_t monotonicNs();
}  // namespace detail

template <class Body>
JitterStats runPeriodic(std::uint64_t period_us, std::uint64_t cycles, Body&& body) {
  JitterStats stats;
  const std::int64_t period = static_cast<std::int64_t>(period_us) * 1000;
  std::int64_t deadline = detail::monotonicNs() + period;
  for (std::uint64_t i = 0; cycles == 0 || i < cycles; ++i) {
    detail::sleepUntilNs(deadline);
    const std::int64_t woke = detail::monotonicNs();
    const bool go_on = body(static_cast<std::uint64_t>(woke / 1000));
    const std::int64_t done = detail::monotonicNs();
    const bool missed = done > deadline + period;
    stats.add(woke - deadline, missed);
    if (!go_on) break;
    deadline += period;
    if (missed) {
      while (deadline <= done) deadline += period;
    }
  }
  return stats;
}

}  // namespace hri::firmware::linux_port
