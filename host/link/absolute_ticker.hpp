#pragma once
// AbsoluteTicker: a periodic loop on absolute deadlines (clock_nanosleep(CLOCK_MONOTONIC,
// TIMER_ABSTIME)), so that the period does not drift with the work done in each cycle. A cycle
// that ends after the next deadline is a miss; the ticker then skips to the next future deadline.
#include <cstdint>

namespace hri::link {

std::uint64_t monotonicUs();  // the executor's time base too (same machine)

class AbsoluteTicker {
 public:
  explicit AbsoluteTicker(std::uint64_t period_us);
  // Sleeps until the next deadline and returns the wake-up time (µs, CLOCK_MONOTONIC).
  std::uint64_t wait();
  std::uint64_t misses() const { return misses_; }
  std::uint64_t maxLatenessUs() const { return max_late_us_; }
  std::uint64_t cycles() const { return cycles_; }

 private:
  std::uint64_t period_us_;
  std::uint64_t deadline_us_;
  std::uint64_t misses_ = 0, max_late_us_ = 0, cycles_ = 0;
};

}  // namespace hri::link
