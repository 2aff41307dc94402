#pragma once
// Training of the encoder-decoder LSTM by backpropagation through time, written with Eigen
// (no libtorch: see docs/prediction.md). Host tool code: allocates freely, never used on the
// real-time path. The forward pass implements the same equations as lstm::NetworkEvaluator.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "prediction/lstm_network.hpp"
#include "prediction/trajectory.hpp"

namespace hri::prediction::training {

// One training window: normalised input increments and the normalised RAW future positions
// relative to the filtered anchor, (raw(t_ref + (k+1)·grid) - anchor) / scale.
struct TrainingSample {
  lstm::InputWindow x;
  lstm::OutputSequence target;
};

// Windows at every raw sample of every trajectory that has a full history and future. The
// inputs come from lstm::encodeHistory over an ObservationHistory fed sample by sample, exactly
// as the predictor sees them at run time.
// spacing_s > 0: windows at least that far apart in time (90 Hz recordings give near-duplicate
// windows at every sample).
std::vector<TrainingSample> buildSamples(const std::vector<HandTrajectory>& data, double scale_m,
                                         double spacing_s = 0.0);
// Rate augmentation: a copy of every trajectory recorded faster than rate_hz, resampled to
// rate_hz by keeping the samples closest to a rate_hz grid with a random phase per trajectory
// (seeded, so reproducible). Slower trajectories are left out (no made-up samples).
std::vector<HandTrajectory> resampleToRate(const std::vector<HandTrajectory>& data, double rate_hz,
                                           std::uint64_t seed);
// RMS of one component of the filtered 0.1 s increment over the data (the normalisation scale).
double incrementScale(const std::vector<HandTrajectory>& data);

struct TrainerConfig {
  int epochs = 20;
  int batch = 64;
  double learning_rate = 2e-3;
  double lr_decay = 0.9;     // per epoch
  double huber_delta = 1.0;  // in normalised units (robust to the camera's jumps in the targets)
  double grad_clip = 1.0;    // global gradient norm
  std::uint64_t seed = 1;
  int max_batches_per_epoch = -1;  // > 0: stop each epoch early (smoke tests)
  // Output = network + gain · newest input increment (lstm::NetworkWeights::baseline_gain).
  double baseline_gain = 0.0;
};

class LstmTrainer {
 public:
  explicit LstmTrainer(const TrainerConfig& config);

  // Parameters in a flat vector (layout: enc0, enc1, dec0, dec1 as wx, wh, b; out.w, out.b;
  // column-major each).
  const Eigen::VectorXd& parameters() const { return theta_; }
  void setParameters(const Eigen::VectorXd& theta) { theta_ = theta; }
  static int parameterCount();
  lstm::NetworkWeights toNetwork() const;
  void fromNetwork(const lstm::NetworkWeights& w);

  // Mean Huber loss over the batch (and its gradient w.r.t. the parameters when grad != null).
  double lossAndGradient(const std::vector<const TrainingSample*>& batch,
                         Eigen::VectorXd* grad) const;
  double meanLoss(const std::vector<TrainingSample>& samples) const;
  // The trainer's forward pass for one window (used to check the inference code against it).
  void forward(const lstm::InputWindow& x, lstm::OutputSequence* y) const;
  // One pass over the shuffled samples with Adam; returns the mean training loss of the epoch.
  double trainEpoch(const std::vector<TrainingSample>& samples);
  int epochsDone() const { return epoch_; }

 private:
  struct Forward;
  void runForward(const std::vector<const TrainingSample*>& batch, Forward* f) const;

  TrainerConfig config_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd adam_m_, adam_v_;
  std::uint64_t rng_state_;
  long adam_t_ = 0;
  int epoch_ = 0;
};

}  // namespace hri::prediction::training
