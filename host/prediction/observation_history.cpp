#include "prediction/observation_history.hpp"

#include <cmath>

namespace hri::prediction {

void ObservationHistory::reset() {
  head_ = 0;
  count_ = 0;
  last_time_ = 0.0;
  has_time_ = false;
  bin_count_ = 0;
}

bool ObservationHistory::observe(double t, const Eigen::Vector3d& p, bool valid) {
  if (!std::isfinite(t) || (has_time_ && t <= last_time_)) return false;
  last_time_ = t;
  has_time_ = true;
  if (!valid) {
    bin_count_ = 0;  // a lost detection closes the entry: samples either side stay apart
    return true;
  }
  if (!p.allFinite()) return false;
  if (count_ > 0 && t - lastValidTime() > kMaxGapS) count_ = 0, head_ = 0, bin_count_ = 0;
  if (count_ > 0 && bin_count_ > 0 && t - bin_start_ < kBinS) {
    // Running mean of the samples of this entry.
    Sample& s = buffer_[(head_ + count_ - 1) % kCapacity];
    ++bin_count_;
    const double w = 1.0 / bin_count_;
    s.t += w * (t - s.t);
    s.p += w * (p - s.p);
    return true;
  }
  bin_start_ = t;
  bin_count_ = 1;
  if (count_ == kCapacity) {
    head_ = (head_ + 1) % kCapacity;
    --count_;
  }
  buffer_[(head_ + count_) % kCapacity] = Sample{t, p};
  ++count_;
  return true;
}

bool ObservationHistory::fitOnce(double tau, double halfwidth, const int* dropped, int n_dropped,
                                 LineFit* out, int* worst) const {
  const double t_hi = tau + halfwidth, t_lo = tau - halfwidth;
  auto isDropped = [&](int i) {
    for (int d = 0; d < n_dropped; ++d) {
      if (dropped[d] == i) return true;
    }
    return false;
  };
  // Sums for least squares of p = a + b (t - tau), per axis with a shared design.
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  Eigen::Vector3d sp = Eigen::Vector3d::Zero(), stp = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = count_ - 1; i >= 0; --i) {
    const Sample& s = sample(i);
    if (s.t > t_hi) continue;
    if (s.t < t_lo) break;
    if (isDropped(i)) continue;
    const double dt = s.t - tau;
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
  } else {
    out->velocity = (s0 * stp - s1 * sp) / det;
    out->position = (sp - s1 * out->velocity) / s0;
  }
  // The sample farthest from the line, if it is an outlier.
  *worst = -1;
  double worst_r = kOutlierM;
  for (int i = count_ - 1; i >= 0 && n >= 3; --i) {
    const Sample& s = sample(i);
    if (s.t > t_hi) continue;
    if (s.t < t_lo) break;
    if (isDropped(i)) continue;
    const double r = (s.p - out->position - out->velocity * (s.t - tau)).norm();
    if (r > worst_r) {
      worst_r = r;
      *worst = i;
    }
  }
  return true;
}

bool ObservationHistory::fit(double tau, double halfwidth, LineFit* out) const {
  int dropped[kMaxDropped];
  int n_dropped = 0, worst = -1;
  if (!fitOnce(tau, halfwidth, dropped, 0, out, &worst)) return false;
  while (worst >= 0 && n_dropped < kMaxDropped) {
    dropped[n_dropped++] = worst;
    if (!fitOnce(tau, halfwidth, dropped, n_dropped, out, &worst)) return false;
  }
  return true;
}

}  // namespace hri::prediction
