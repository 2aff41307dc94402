#pragma once
// The q-quantile of a sample (nearest rank, the element at floor(q·n)); 0 for an empty sample.
// The planning-time figures of hri sim and hri run.
#include <algorithm>
#include <vector>

namespace hri::pipeline {

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace hri::pipeline
