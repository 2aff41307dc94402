#pragma once
// Online expert selection: several predictors see the same observations; each is scored causally
// by how well its own earlier forecasts (made every issue_interval_s, at score_dt .. score_steps ·
// score_dt ahead) matched the positions observed since, as an exponentially weighted mean error
// with time constant memory_s. predict() forecasts with the best-scored expert (or, with
// softmax_beta > 0, a weighted mix). Why: no single predictor is best on every kind of motion
// (zero velocity on the slow, noisy LEGO recordings, the Kalman filters on clean VR reaches), and
// which one is best can be told from the last seconds of the same hand.
// Allocation-free after construction: fixed arrays, no containers that grow.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "prediction/hand_predictor.hpp"

namespace hri::prediction {

struct ExpertSelectionConfig {
  double memory_s = 2.0;           // time constant of the weighted error (s of observation time)
  double score_dt = 0.1;           // scored forecast steps: score_dt, 2·score_dt, ...
  int score_steps = 5;             // ... up to score_steps · score_dt (0.5 s: the ADE that counts)
  double issue_interval_s = 0.1;   // how often every expert's forecast is stored for scoring
  double softmax_beta = 0.0;       // 0: the best expert; > 0: weights exp(-beta·(e/e_min - 1))
  int min_updates = 10;            // scored steps before an expert's score counts
  double max_target_gap_s = 0.25;  // targets between samples further apart are not scored
  // Hysteresis (why: where the experts' recent errors differ by less than their noise, a
  // selection that follows the lowest score switches on noise, and every switch away from the
  // expert that is best on average costs). The held expert's score counts as
  // (1 - hold_margin) · score when experts are compared, so another must be better by that
  // relative margin to take over; the prior expert is held from the start and its score counts
  // as (1 - prior_margin) · score at all times, so the selection falls back to it whenever no
  // other is clearly better. After a switch the new expert is held for min_dwell_s (s of
  // observation time; best-expert mode only). All 0: the plain lowest score.
  double hold_margin = 0.0;
  double prior_margin = 0.0;
  double min_dwell_s = 0.0;
  int prior = 0;  // index of the prior expert
};

class ExpertSelectionPredictor final : public HandPredictor {
 public:
  static constexpr int kMaxExperts = 6;
  static constexpr int kMaxScoreSteps = 10;
  static constexpr int kRing = 24;  // stored forecasts (>= score horizon / issue interval + 1)

  // Experts in order of preference while no score counts yet. Returns a usable object only if
  // valid(config, n) holds (the factory checks; the constructor clamps to stay in bounds).
  ExpertSelectionPredictor(std::string name, std::vector<std::unique_ptr<HandPredictor>> experts,
                           const ExpertSelectionConfig& config);
  // Empty string if the configuration fits the fixed buffers, else what is wrong.
  static std::string check(const ExpertSelectionConfig& config, int experts);

  const char* name() const override { return name_.c_str(); }
  void reset() override;
  void observe(double t, const Eigen::Vector3d& p, bool valid) override;
  bool predict(double dt, int steps, Eigen::Vector3d* out) override;
  // The chosen expert's validated radius; for a mix, the sphere around the mix that holds every
  // weighted expert's inflated forecast.
  double uncertaintyRadius(int k) const override;
  double firstStepSpeed(const Eigen::Vector3d& from, double dt,
                        const Eigen::Vector3d* out) const override;

  int experts() const { return count_; }
  HandPredictor& expert(int e) { return *experts_[static_cast<size_t>(e)]; }
  // Expert used by the latest predict() (-1: a mix of several, or none).
  int chosen() const { return chosen_; }
  // Expert the hysteresis holds now (updated as observations are scored, not by predict()).
  int held() const { return held_; }
  // The score experts are compared by: score(e) discounted by the hold and prior margins.
  double comparedScore(int e) const;
  // Weighted mean error of expert e (m), and whether it counts yet.
  double score(int e) const;
  bool scored(int e) const { return updates_[static_cast<size_t>(e)] >= config_.min_updates; }

 private:
  struct Issued {
    double t = 0.0;
    bool active = false;
    int next_step = 0;        // first step not yet scored
    std::uint32_t valid = 0;  // bit e: expert e forecast
    std::array<std::array<Eigen::Vector3d, kMaxScoreSteps>, kMaxExperts> f{};
  };
  void scoreTargets(double t, const Eigen::Vector3d& p);
  void issue(double t);
  void update(int e, double t, double err);
  void updateHeld(double t);

  std::string name_;
  std::vector<std::unique_ptr<HandPredictor>> experts_;  // sized once in the constructor
  int count_ = 0;
  ExpertSelectionConfig config_;
  std::array<Issued, kRing> ring_{};
  int ring_next_ = 0;
  std::array<double, kMaxExperts> sum_{}, weight_{}, t_update_{};
  std::array<int, kMaxExperts> updates_{};
  bool have_t_ = false, have_prev_ = false;
  double t_last_ = 0.0, prev_t_ = 0.0, next_issue_t_ = 0.0;
  Eigen::Vector3d prev_p_ = Eigen::Vector3d::Zero();
  int chosen_ = -1;
  int held_ = 0;
  double held_since_t_ = 0.0;
  // Mix mode: every expert's latest forecast, the mix's radii and first steps.
  std::array<std::array<Eigen::Vector3d, kMaxPredictionSteps>, kMaxExperts> mix_f_{};
  std::array<double, kMaxExperts> mix_w_{};
  std::array<double, kMaxPredictionSteps> radius_{};
  int radius_steps_ = 0;
};

}  // namespace hri::prediction
