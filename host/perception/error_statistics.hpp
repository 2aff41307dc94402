#pragma once
// Summary of 3D errors against ground truth (for tests, results and the CLI).
#include <vector>

namespace hri::perception {

struct ErrorStatistics {
  int count = 0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};

// Percentiles by the nearest-rank method on a sorted copy.
ErrorStatistics errorStatistics(std::vector<double> errors);

}  // namespace hri::perception
