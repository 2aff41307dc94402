#include "hands/replay_speed_gate.hpp"

#include <algorithm>

namespace hri::hands {

std::size_t gateImplausibleSpeeds(const std::vector<double>& t, std::vector<Eigen::Vector3d>& p,
                                  double max_speed, double max_excursion_s) {
  const std::size_t n = std::min(t.size(), p.size());
  if (n < 2) return 0;
  std::vector<char> gated(n, 0);
  auto reachable = [&](std::size_t from, std::size_t to) {
    return (p[to] - p[from]).norm() <= max_speed * (t[to] - t[from]);
  };
  // 1. Excursions: out with a jump, back with a jump near where the hand was.
  for (std::size_t i = 1; i < n; ++i) {
    if (reachable(i - 1, i)) continue;
    const std::size_t before = i - 1;
    for (std::size_t k = i + 1; k < n && t[k] - t[before] <= max_excursion_s; ++k) {
      if (!reachable(k - 1, k) && reachable(before, k)) {
        std::fill(gated.begin() + static_cast<std::ptrdiff_t>(i),
                  gated.begin() + static_cast<std::ptrdiff_t>(k), 1);
        i = k - 1;  // continue after the return
        break;
      }
    }
  }
  // 2. Speed from the last accepted sample.
  std::size_t last = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (gated[i]) continue;
    if (reachable(last, i)) {
      last = i;
    } else {
      gated[i] = 1;
    }
  }
  // Fill the gaps between accepted samples.
  std::size_t count = 0;
  std::size_t prev = 0;  // the last accepted sample
  for (std::size_t i = 1; i < n; ++i) {
    if (gated[i]) {
      ++count;
      continue;
    }
    for (std::size_t j = prev + 1; j < i; ++j) {
      const double s = (t[j] - t[prev]) / (t[i] - t[prev]);
      p[j] = p[prev] + s * (p[i] - p[prev]);
    }
    prev = i;
  }
  for (std::size_t j = prev + 1; j < n; ++j) p[j] = p[prev];
  return count;
}

}  // namespace hri::hands
