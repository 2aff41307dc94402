#pragma once
// Fixed-capacity history of raw hand observations with a robust local line fit, the filter that
// every predictor here uses: raw camera samples jump by up to ~0.13 m, so predictors work on
// positions and velocities from a least-squares line through a short window, refitted without
// the worst sample while that one lies farther than kOutlierM from the line (a few times at most).
#include <Eigen/Core>
#include <array>

namespace hri::prediction {

struct LineFit {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // at the query time
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s (zero when only one sample)
  int samples = 0;
};

// Front end for any sensor rate: samples closer than kBinS to the first sample of the latest
// entry are averaged into that entry (position and time), so the ring holds at most
// kInternalRateHz entries per second and always spans at least kCapacity / kInternalRateHz
// (2.1 s), whatever the input rate (15 Hz cameras pass unchanged; 90-240 Hz tracking is
// averaged down, which also lowers its noise). Before, 128 raw samples at more than ~134 Hz no
// longer covered the LSTM's 1.2 s and it silently fell back to constant velocity.
class ObservationHistory {
 public:
  static constexpr int kCapacity = 128;
  static constexpr double kInternalRateHz = 60.0;
  static constexpr double kBinS = 1.0 / kInternalRateHz;
  // The span the ring is guaranteed to cover at any input rate.
  static constexpr double kMinSpanS = (kCapacity - 1) * kBinS;
  // A gap longer than this without a valid sample breaks the history (old motion is unrelated).
  static constexpr double kMaxGapS = 0.5;
  // Samples farther than this from the line are dropped, worst first, at most kMaxDropped.
  static constexpr double kOutlierM = 0.025;
  static constexpr int kMaxDropped = 3;

  void reset();
  // Returns false (and ignores the sample) for non-finite or non-increasing time or position.
  bool observe(double t, const Eigen::Vector3d& p, bool valid);

  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  // Time of the latest call to observe() (valid or not), and of the latest valid sample.
  double lastTime() const { return last_time_; }
  double lastValidTime() const { return sample(count_ - 1).t; }
  double oldestValidTime() const { return sample(0).t; }

  // Robust line fit over the valid samples in [tau - halfwidth, min(tau + halfwidth, latest)],
  // evaluated at tau. False if no sample lies in the window.
  bool fit(double tau, double halfwidth, LineFit* out) const;

 private:
  struct Sample {
    double t = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
  };
  const Sample& sample(int i) const { return buffer_[(head_ + i) % kCapacity]; }
  // Least squares over the window without the samples (indices) in dropped[0..n_dropped).
  bool fitOnce(double tau, double halfwidth, const int* dropped, int n_dropped, LineFit* out,
               int* worst) const;

  std::array<Sample, kCapacity> buffer_{};
  int head_ = 0;
  int count_ = 0;
  double last_time_ = 0.0;
  bool has_time_ = false;
  double bin_start_ = 0.0;  // time of the first raw sample averaged into the latest entry
  int bin_count_ = 0;       // raw samples in the latest entry (0: no open entry)
};

}  // namespace hri::prediction
