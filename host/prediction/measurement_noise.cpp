#include "prediction/measurement_noise.hpp"

#include <algorithm>
#include <cmath>

namespace hri::prediction {

namespace {
double median(std::vector<double>* v) {
  if (v->empty()) return 0.0;
  const auto mid = v->begin() + static_cast<long>(v->size() / 2);
  std::nth_element(v->begin(), mid, v->end());
  return *mid;
}
}  // namespace

SourceNoise estimateMeasurementNoise(const std::vector<HandTrajectory>& data) {
  std::vector<double> abs_res, steps;
  for (const HandTrajectory& tr : data) {
    for (std::size_t i = 1; i + 1 < tr.t.size(); ++i) {
      if (!tr.valid[i - 1] || !tr.valid[i] || !tr.valid[i + 1]) continue;
      const double span = tr.t[i + 1] - tr.t[i - 1];
      if (!(span > 0.0)) continue;
      steps.push_back(tr.t[i] - tr.t[i - 1]);
      const double a = (tr.t[i] - tr.t[i - 1]) / span;
      const double gain = std::sqrt(1.0 + a * a + (1.0 - a) * (1.0 - a));
      const Eigen::Vector3d r = tr.p[i] - (tr.p[i - 1] + a * (tr.p[i + 1] - tr.p[i - 1]));
      for (int k = 0; k < 3; ++k) abs_res.push_back(std::abs(r[k]) / gain);
    }
  }
  SourceNoise n;
  double ss = 0.0;
  for (double r : abs_res) ss += r * r;
  n.rms_m = abs_res.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(abs_res.size()));
  n.residuals = abs_res.size() / 3;
  n.median_step_s = median(&steps);
  n.sigma_m = 1.4826 * median(&abs_res);  // MAD of a zero-mean Gaussian -> sigma
  return n;
}

}  // namespace hri::prediction
