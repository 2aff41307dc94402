#include "link/absolute_ticker.hpp"

#include <time.h>

#include <cerrno>

namespace hri::link {

std::uint64_t monotonicUs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
         static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

AbsoluteTicker::AbsoluteTicker(std::uint64_t period_us)
    : period_us_(period_us == 0 ? 1 : period_us), deadline_us_(monotonicUs() + period_us_) {}

std::uint64_t AbsoluteTicker::wait() {
  std::uint64_t now = monotonicUs();
  if (now > deadline_us_ + period_us_) {  // the previous cycle overran the next deadline
    ++misses_;
    while (deadline_us_ <= now) deadline_us_ += period_us_;
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_us_ / 1000000u);
  ts.tv_nsec = static_cast<long>((deadline_us_ % 1000000u) * 1000u);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  now = monotonicUs();
  if (now > deadline_us_ && now - deadline_us_ > max_late_us_) max_late_us_ = now - deadline_us_;
  deadline_us_ += period_us_;
  ++cycles_;
  return now;
}

}  // namespace hri::link
