#include "perception/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hri::perception {

ErrorStatistics errorStatistics(std::vector<double> e) {
  ErrorStatistics s;
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  const auto rank = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(e.size())));
    return e[std::clamp<std::size_t>(k, 1, e.size()) - 1];
  };
  s.count = static_cast<int>(e.size());
  s.median = rank(0.5);
  s.p95 = rank(0.95);
  s.max = e.back();
  s.mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(e.size());
  return s;
}

}  // namespace hri::perception
