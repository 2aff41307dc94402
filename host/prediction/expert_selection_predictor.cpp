#include "prediction/expert_selection_predictor.hpp"

#include <algorithm>
#include <cmath>

namespace hri::prediction {

namespace {
// Weights below this do not enter a mix (nor its radius).
constexpr double kMinMixWeight = 0.01;
}  // namespace

std::string ExpertSelectionPredictor::check(const ExpertSelectionConfig& c, int experts) {
  if (experts < 1 || experts > kMaxExperts) {
    return "needs 1 to " + std::to_string(kMaxExperts) + " experts";
  }
  if (!(c.memory_s > 0.0 && c.memory_s <= 1000.0)) return "memory must be in (0, 1000] s";
  if (!(c.score_dt > 0.0 && c.score_dt <= 1.0)) return "score step must be in (0, 1] s";
  if (c.score_steps < 1 || c.score_steps > kMaxScoreSteps) return "score steps must be 1..10";
  if (!(c.issue_interval_s > 0.0 && c.issue_interval_s <= 1.0)) {
    return "issue interval must be in (0, 1] s";
  }
  // Every stored forecast must stay in the ring until its last step is scored.
  if (c.score_dt * c.score_steps / c.issue_interval_s + 2 > kRing) {
    return "score horizon / issue interval exceeds the forecast ring";
  }
  if (!(c.softmax_beta >= 0.0 && c.softmax_beta <= 1000.0)) return "beta must be in [0, 1000]";
  if (c.min_updates < 0) return "min updates must be >= 0";
  if (!(c.max_target_gap_s > 0.0)) return "max target gap must be > 0";
  if (!(c.hold_margin >= 0.0 && c.hold_margin < 1.0)) return "hold margin must be in [0, 1)";
  if (!(c.prior_margin >= 0.0 && c.prior_margin < 1.0)) return "prior margin must be in [0, 1)";
  if (!(c.min_dwell_s >= 0.0 && c.min_dwell_s <= 1000.0)) return "dwell must be in [0, 1000] s";
  if (c.prior < 0 || c.prior >= experts) return "prior must be one of the experts";
  return {};
}

ExpertSelectionPredictor::ExpertSelectionPredictor(
    std::string name, std::vector<std::unique_ptr<HandPredictor>> experts,
    const ExpertSelectionConfig& config)
    : name_(std::move(name)), experts_(std::move(experts)), config_(config) {
  count_ = std::min(static_cast<int>(experts_.size()), kMaxExperts);
  config_.score_steps = std::clamp(config_.score_steps, 1, kMaxScoreSteps);
  config_.prior = std::clamp(config_.prior, 0, std::max(count_ - 1, 0));
  reset();
}

void ExpertSelectionPredictor::reset() {
  for (int e = 0; e < count_; ++e) experts_[static_cast<size_t>(e)]->reset();
  for (Issued& i : ring_) i.active = false;
  ring_next_ = 0;
  sum_.fill(0.0);
  weight_.fill(0.0);
  t_update_.fill(0.0);
  updates_.fill(0);
  have_t_ = have_prev_ = false;
  chosen_ = -1;
  held_ = config_.prior;
  held_since_t_ = 0.0;
  radius_steps_ = 0;
}

double ExpertSelectionPredictor::score(int e) const {
  const auto i = static_cast<size_t>(e);
  return weight_[i] > 0.0 ? sum_[i] / weight_[i] : 0.0;
}

double ExpertSelectionPredictor::comparedScore(int e) const {
  double s = score(e);
  if (e == held_) s *= 1.0 - config_.hold_margin;
  if (e == config_.prior) s *= 1.0 - config_.prior_margin;
  return s;
}

void ExpertSelectionPredictor::updateHeld(double t) {
  int best = -1;
  for (int e = 0; e < count_; ++e) {
    if (scored(e) && (best < 0 || comparedScore(e) < comparedScore(best))) best = e;
  }
  if (best < 0 || best == held_) return;  // nothing scored yet: the prior stays
  // An unscored held expert (it could not forecast yet) has nothing to hold on to.
  if (scored(held_) && t - held_since_t_ < config_.min_dwell_s) return;
  held_ = best;
  held_since_t_ = t;
}

void ExpertSelectionPredictor::update(int e, double t, double err) {
  const auto i = static_cast<size_t>(e);
  // Time-based decay, so the memory does not depend on the sensor rate.
  const double decay = updates_[i] > 0 ? std::exp(-(t - t_update_[i]) / config_.memory_s) : 0.0;
  sum_[i] = decay * sum_[i] + err;
  weight_[i] = decay * weight_[i] + 1.0;
  t_update_[i] = t;
  ++updates_[i];
}

void ExpertSelectionPredictor::scoreTargets(double t, const Eigen::Vector3d& p) {
  const bool near = t - prev_t_ <= config_.max_target_gap_s;
  for (Issued& is : ring_) {
    if (!is.active) continue;
    while (is.next_step < config_.score_steps) {
      const double target_t = is.t + (is.next_step + 1) * config_.score_dt;
      if (target_t > t) break;
      if (near && target_t >= prev_t_) {
        const double a = (target_t - prev_t_) / (t - prev_t_);
        const Eigen::Vector3d target = prev_p_ + a * (p - prev_p_);
        for (int e = 0; e < count_; ++e) {
          if (is.valid & (1u << e)) {
            update(
                e, t,
                (is.f[static_cast<size_t>(e)][static_cast<size_t>(is.next_step)] - target).norm());
          }
        }
      }
      ++is.next_step;
    }
    if (is.next_step >= config_.score_steps) is.active = false;
  }
}

void ExpertSelectionPredictor::issue(double t) {
  Issued& is = ring_[static_cast<size_t>(ring_next_)];
  ring_next_ = (ring_next_ + 1) % kRing;
  is.t = t;
  is.next_step = 0;
  is.valid = 0;
  for (int e = 0; e < count_; ++e) {
    if (experts_[static_cast<size_t>(e)]->predict(config_.score_dt, config_.score_steps,
                                                  is.f[static_cast<size_t>(e)].data())) {
      is.valid |= 1u << e;
    }
  }
  is.active = is.valid != 0;
}

void ExpertSelectionPredictor::observe(double t, const Eigen::Vector3d& p, bool valid) {
  for (int e = 0; e < count_; ++e) experts_[static_cast<size_t>(e)]->observe(t, p, valid);
  if (!std::isfinite(t) || (have_t_ && t <= t_last_)) return;  // as every expert ignores it
  have_t_ = true;
  t_last_ = t;
  if (!valid || !p.allFinite()) return;  // a lost detection: nothing to score, nothing to issue
  if (have_prev_) {
    scoreTargets(t, p);
    updateHeld(t);
  }
  prev_t_ = t;
  prev_p_ = p;
  have_prev_ = true;
  if (t >= next_issue_t_ - 1e-9 || t + config_.issue_interval_s < next_issue_t_) {
    issue(t);
    next_issue_t_ = t + config_.issue_interval_s;
  }
}

bool ExpertSelectionPredictor::predict(double dt, int steps, Eigen::Vector3d* out) {
  chosen_ = -1;
  radius_steps_ = 0;
  if (out == nullptr || !(dt > 0.0) || steps <= 0) return false;
  steps = std::min(steps, kMaxPredictionSteps);
  // Experts by compared score (scored ones first, best first), then the rest in order of
  // preference (the prior first).
  std::array<int, kMaxExperts> order{};
  for (int e = 0; e < count_; ++e) order[static_cast<size_t>(e)] = e;
  if (config_.prior > 0) {
    std::rotate(order.begin(), order.begin() + config_.prior, order.begin() + config_.prior + 1);
  }
  const auto before = [&](int a, int b) {
    if (scored(a) != scored(b)) return scored(a);
    return scored(a) && comparedScore(a) < comparedScore(b);
  };
  // Insertion sort: stable, and unlike std::stable_sort it never asks for a buffer.
  for (int i = 1; i < count_; ++i) {
    const int e = order[static_cast<size_t>(i)];
    int j = i;
    for (; j > 0 && before(e, order[static_cast<size_t>(j - 1)]); --j) {
      order[static_cast<size_t>(j)] = order[static_cast<size_t>(j - 1)];
    }
    order[static_cast<size_t>(j)] = e;
  }
  if (config_.softmax_beta <= 0.0) {
    // The held expert; if it cannot forecast now, the next by compared score.
    if (experts_[static_cast<size_t>(held_)]->predict(dt, steps, out)) {
      chosen_ = held_;
      return true;
    }
    for (int i = 0; i < count_; ++i) {
      const int e = order[static_cast<size_t>(i)];
      if (experts_[static_cast<size_t>(e)]->predict(dt, steps, out)) {
        chosen_ = e;
        return true;
      }
    }
    return false;
  }
  // Mix of the scored experts that can forecast now; none scored: the first one that can.
  double best = 0.0, total = 0.0;
  int n = 0, first = -1;
  for (int i = 0; i < count_; ++i) {
    const int e = order[static_cast<size_t>(i)];
    const auto ei = static_cast<size_t>(e);
    mix_w_[ei] = 0.0;
    if (!experts_[ei]->predict(dt, steps, mix_f_[ei].data())) continue;
    if (first < 0) first = e;
    if (!scored(e)) continue;
    if (n == 0) best = std::max(comparedScore(e), 1e-9);  // order: the first scored is the best
    mix_w_[ei] = std::exp(-config_.softmax_beta * (comparedScore(e) / best - 1.0));
    total += mix_w_[ei];
    ++n;
  }
  if (first < 0) return false;
  if (n == 0) {
    mix_w_[static_cast<size_t>(first)] = total = 1.0;
  }
  for (int e = 0; e < count_; ++e) {
    double& w = mix_w_[static_cast<size_t>(e)];
    w /= total;
    if (w < kMinMixWeight) w = 0.0;
  }
  total = 0.0;
  for (int e = 0; e < count_; ++e) total += mix_w_[static_cast<size_t>(e)];
  for (int k = 0; k < steps; ++k) {
    const auto ki = static_cast<size_t>(k);
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int e = 0; e < count_; ++e)
      m += mix_w_[static_cast<size_t>(e)] * mix_f_[static_cast<size_t>(e)][ki];
    out[k] = m / total;
    double r = 0.0;
    for (int e = 0; e < count_; ++e) {
      if (mix_w_[static_cast<size_t>(e)] > 0.0) {
        r = std::max(r, (mix_f_[static_cast<size_t>(e)][ki] - out[k]).norm() +
                            experts_[static_cast<size_t>(e)]->uncertaintyRadius(k));
      }
    }
    radius_[ki] = r;
  }
  radius_steps_ = steps;
  if (n <= 1) chosen_ = n == 0 ? first : order[0];
  return true;
}

double ExpertSelectionPredictor::uncertaintyRadius(int k) const {
  if (config_.softmax_beta > 0.0 && k >= 0 && k < radius_steps_) {
    return radius_[static_cast<size_t>(k)];
  }
  const int e = chosen_ >= 0 ? chosen_ : 0;
  return experts_[static_cast<size_t>(e)]->uncertaintyRadius(k);
}

double ExpertSelectionPredictor::firstStepSpeed(const Eigen::Vector3d& from, double dt,
                                                const Eigen::Vector3d* out) const {
  if (config_.softmax_beta <= 0.0 || radius_steps_ == 0) {
    if (chosen_ >= 0) return experts_[static_cast<size_t>(chosen_)]->firstStepSpeed(from, dt, out);
    return HandPredictor::firstStepSpeed(from, dt, out);
  }
  // A mix moves slower than its fastest member: the fastest weighted forecast sets the margin.
  double v = HandPredictor::firstStepSpeed(from, dt, out);
  for (int e = 0; e < count_; ++e) {
    if (mix_w_[static_cast<size_t>(e)] > 0.0) {
      v = std::max(v, (mix_f_[static_cast<size_t>(e)][0] - from).norm() / dt);
    }
  }
  return v;
}

}  // namespace hri::prediction
