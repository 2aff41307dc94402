#include "prediction/motion_gated_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace hri::prediction {

namespace {
// Relative slack on the fit window, so that a sample exactly window_s back is inside it whatever
// the rounding (the speed noise counts it).
constexpr double kWindowSlack = 1e-6;
}  // namespace

std::string MotionGatedPredictor::check(const MotionGateConfig& c) {
  if (!(c.k_sigma >= 0.0 && c.k_sigma <= 1000.0)) return "k must be in [0, 1000]";
  if (!(c.min_speed_mps >= 0.0 && c.min_speed_mps <= 10.0)) return "v must be in [0, 10] m/s";
  if (!(c.window_s > 0.0 && c.window_s <= 1.0)) return "w must be in (0, 1] s";
  if (!(c.off_ratio > 0.0 && c.off_ratio <= 1.0)) return "off must be in (0, 1]";
  if (!(c.hold_s >= 0.0 && c.hold_s <= 100.0)) return "hold must be in [0, 100] s";
  if (!(c.max_speed_mps >= 0.0 && c.max_speed_mps <= 100.0)) return "vmax must be in [0, 100]";
  if (!(c.sigma_m >= 0.0) || !(c.step_s > 0.0)) return "the source noise must be known";
  if (!(c.k_sigma > 0.0 || c.min_speed_mps > 0.0)) return "k or v must be > 0";
  return {};
}

double MotionGatedPredictor::speedNoise(const MotionGateConfig& c, int samples) {
  // The front end averages samples closer than its bin: fewer, less noisy entries.
  const double h = std::max(c.step_s, ObservationHistory::kBinS);
  const double sigma = c.sigma_m * std::sqrt(c.step_s / h);
  const double full = std::floor(c.window_s / h + kWindowSlack) + 1.0;
  const double n = std::max(2.0, samples > 0 ? std::min<double>(samples, full) : full);
  // var(slope) = sigma^2 / sum (t_i - mean)^2 = 12 sigma^2 / (n (n^2 - 1) h^2).
  return sigma * std::sqrt(12.0 / (n * (n * n - 1.0))) / h;
}

MotionGatedPredictor::MotionGatedPredictor(std::string name, std::unique_ptr<HandPredictor> rest,
                                           std::unique_ptr<HandPredictor> moving,
                                           const MotionGateConfig& config)
    : name_(std::move(name)),
      rest_(std::move(rest)),
      moving_expert_(std::move(moving)),
      config_(config) {
  // Per sample count: a fit through few samples (after a start or a gap) is noisier.
  for (int n = 0; n <= ObservationHistory::kCapacity; ++n) {
    thresholds_[static_cast<size_t>(n)] =
        std::max(config_.min_speed_mps, config_.k_sigma * speedNoise(config_, n));
  }
  threshold_ = thresholds_[0];
  reset();
}

void MotionGatedPredictor::reset() {
  rest_->reset();
  moving_expert_->reset();
  history_.reset();
  moving_ = below_ = false;
  have_prev_ = have_jump_ = false;
  below_since_t_ = 0.0;
  speed_ = 0.0;
  used_ = rest_.get();
}

void MotionGatedPredictor::observe(double t, const Eigen::Vector3d& p, bool valid) {
  rest_->observe(t, p, valid);
  moving_expert_->observe(t, p, valid);
  if (!history_.observe(t, p, valid) || !valid) return;
  if (t - prev_t_ > ObservationHistory::kMaxGapS) have_prev_ = false;
  // A step between consecutive samples faster than any hand is a sensor jump: while it is in
  // the fit window, the fitted speed is the jump's, not the hand's.
  if (config_.max_speed_mps > 0.0 && have_prev_ &&
      (p - prev_p_).norm() > config_.max_speed_mps * (t - prev_t_)) {
    last_jump_t_ = t;
    have_jump_ = true;
  }
  prev_p_ = p;
  prev_t_ = t;
  have_prev_ = true;
  LineFit fit;
  // Too little history (or after a gap: the history restarts) reads as rest.
  if (!history_.fit(t, config_.window_s * (1.0 + kWindowSlack), &fit) || fit.samples < 2) {
    speed_ = 0.0;
    moving_ = below_ = false;
    return;
  }
  speed_ = fit.velocity.norm();
  const double threshold =
      thresholds_[static_cast<size_t>(std::min(fit.samples, ObservationHistory::kCapacity))];
  const bool plausible =
      config_.max_speed_mps <= 0.0 ||
      (speed_ <= config_.max_speed_mps && (!have_jump_ || t - last_jump_t_ > config_.window_s));
  if (!moving_) {
    moving_ = plausible && speed_ > threshold;
    below_ = false;
    return;
  }
  if (speed_ >= config_.off_ratio * threshold) {
    below_ = false;
    return;
  }
  if (!below_) {
    below_ = true;
    below_since_t_ = t;
  }
  if (t - below_since_t_ >= config_.hold_s) moving_ = below_ = false;
}

bool MotionGatedPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  if (moving_ && moving_expert_->predict(dt, steps, out)) {
    used_ = moving_expert_.get();
    return true;
  }
  used_ = rest_.get();
  return rest_->predict(dt, steps, out);
}

double MotionGatedPredictor::uncertaintyRadius(int k) const {
  return used_->uncertaintyRadius(k);
}

double MotionGatedPredictor::firstStepSpeed(const Eigen::Vector3d& from, double dt,
                                            const Eigen::Vector3d* out) const {
  return used_->firstStepSpeed(from, dt, out);
}

}  // namespace hri::prediction
