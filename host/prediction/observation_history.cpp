#include "prediction/observation_history.hpp"

#include <cmath>

namespace hri::prediction {

void ObservationHistory::reset() {
  head_ = 0;
  count_ = 0;
  last_time_ = 0.0;
  has_time_ = false;
}

bool ObservationHistory::observe(double t, const Eigen::Vector3d& p, bool valid) {
  if (!std::isfinite(t) || (has_time_ && t <= last_time_)) return false;
  last_time_ = t;
  has_time_ = true;
  if (!valid) return true;
  if (!p.allFinite()) return false;
  if (count_ > 0 && t - lastValidTime() > kMaxGapS) count_ = 0, head_ = 0;
  if (count_ == kCapacity) {
    head_ = (head_ + 1) % kCapacity;
    --count_;
  }
  buffer_[(head_ + count_) % kCapacity] = Sample{t, p};
  ++count_;
  return true;
}

bool ObservationHistory::fitOnce(double tau, double halfwidth, const LineFit* reject_around,
                                 LineFit* out) const {
  const double t_hi = tau + halfwidth, t_lo = tau - halfwidth;
  // Sums for least squares of p = a + b (t - tau), per axis with a shared design.
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  Eigen::Vector3d sp = Eigen::Vector3d::Zero(), stp = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = count_ - 1; i >= 0; --i) {
    const Sample& s = sample(i);
    if (s.t > t_hi) continue;
    if (s.t < t_lo) break;
    const double dt = s.t - tau;
    if (reject_around != nullptr &&
        (s.p - reject_around->position - reject_around->velocity * dt).norm() > kOutlierM) {
      continue;
    }
    s0 += 1.0;
    s1 += dt;
    s2 += dt * dt;
    sp += s.p;
    stp += dt * s.p;
    ++n;
  }
  if (n == 0) return false;
  const double det = s0 * s2 - s1 * s1;
  out->samples = n;
  if (n < 2 || det < 1e-12 * s0 * s0) {
    out->position = sp / s0;
    out->velocity.setZero();
    return true;
  }
  out->velocity = (s0 * stp - s1 * sp) / det;
  out->position = (sp - s1 * out->velocity) / s0;
  return true;
}

bool ObservationHistory::fit(double tau, double halfwidth, LineFit* out) const {
  LineFit first;
  if (!fitOnce(tau, halfwidth, nullptr, &first)) return false;
  if (first.samples < 3 || !fitOnce(tau, halfwidth, &first, out)) *out = first;
  return true;
}

}  // namespace hri::prediction
