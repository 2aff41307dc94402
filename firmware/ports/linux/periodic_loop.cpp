#include "firmware/ports/linux/periodic_loop.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace hri::firmware::linux_port {

RealtimeSetup configureRealtime(bool lock_memory, int priority) {
  RealtimeSetup r;
  std::size_t used = 0;
  auto append = [&](const char* format, const char* detail) {
    if (used >= sizeof r.message) return;
    const int n = std::snprintf(r.message + used, sizeof r.message - used, format, detail);
    if (n > 0) used += static_cast<std::size_t>(n);
  };
  if (lock_memory) {
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
      append("memory locked (mlockall)%s; ", "");
    } else {
      append("mlockall failed (%s): pages may fault in the loop; ", std::strerror(errno));
    }
  }
  if (priority > 0) {
    sched_param sp{};
    sp.sched_priority = priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &sp) == 0) {
      r.fifo = true;
      char number[16];
      std::snprintf(number, sizeof number, "%d", priority);
      append("SCHED_FIFO priority %s", number);
    } else {
      append(
          "SCHED_FIFO not permitted (%s; needs CAP_SYS_NICE or an rtprio limit): running with "
          "normal scheduling",
          std::strerror(errno));
    }
  } else {
    append("normal scheduling (SCHED_FIFO not requested)%s", "");
  }
  return r;
}

namespace detail {
std::int64_t monotonicNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}
void sleepUntilNs(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = deadline_ns / 1000000000;
  ts.tv_nsec = deadline_ns % 1000000000;
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}
}  // namespace detail

std::uint64_t monotonicNowUs() {
  return static_cast<std::uint64_t>(detail::monotonicNs() / 1000);
}

void JitterStats::add(std::int64_t latency_ns, bool missed) {
  if (latency_ns < 0) latency_ns = 0;
  std::size_t bin = static_cast<std::size_t>(latency_ns / 1000);
  if (bin >= kBins) bin = kBins - 1;
  ++bins_[bin];
  ++n_;
  if (missed) ++misses_;
  if (latency_ns > max_ns_) max_ns_ = latency_ns;
}

double JitterStats::percentileUs(double p) const {
  if (n_ == 0) return 0;
  const auto want = static_cast<std::uint64_t>(p / 100.0 * static_cast<double>(n_ - 1)) + 1;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= want) return static_cast<double>(i);
  }
  return static_cast<double>(kBins - 1);
}

const char* JitterStats::summary(char* buf, std::size_t size) const {
  std::snprintf(buf, size,
                "cycles %llu, wake-up latency p50 %.0f us, p99 %.0f us, max %.0f us, deadline "
                "misses %llu",
                static_cast<unsigned long long>(n_), percentileUs(50), percentileUs(99), maxUs(),
                static_cast<unsigned long long>(misses_));
  return buf;
}

}  // namespace hri::firmware::linux_port
