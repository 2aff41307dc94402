#pragma once
// Encoder-decoder LSTM (paper, "Human Hand Motion Prediction"): a stacked recurrent encoder reads
// the last kWindow filtered 0.1 s increments of the hand position; a stacked decoder, started
// from the encoder's states, emits the next kSteps increments, each fed back as its next input.
// Inference only, fixed-size Eigen, no allocation; the trainer (training/lstm_trainer.*)
// implements the same equations for backpropagation through time.
#include <Eigen/Core>

namespace hri::prediction::lstm {

inline constexpr int kInput = 3;    // normalised increment of the filtered position per grid step
inline constexpr int kHidden = 24;  // per layer
inline constexpr int kLayers = 2;   // encoder and decoder each
inline constexpr int kWindow = 10;  // encoder steps (1.0 s of history at the 0.1 s grid)
inline constexpr int kSteps = 10;   // decoder steps (1.0 s of future)
inline constexpr double kGridS = 0.1;
inline constexpr int kGates = 4 * kHidden;  // gate rows in order i, f, g, o

template <int In>
struct CellWeights {
  Eigen::Matrix<double, kGates, In> wx = Eigen::Matrix<double, kGates, In>::Zero();
  Eigen::Matrix<double, kGates, kHidden> wh = Eigen::Matrix<double, kGates, kHidden>::Zero();
  Eigen::Matrix<double, kGates, 1> b = Eigen::Matrix<double, kGates, 1>::Zero();
};

struct NetworkWeights {
  CellWeights<kInput> enc0;
  CellWeights<kHidden> enc1;
  CellWeights<kInput> dec0;
  CellWeights<kHidden> dec1;
  Eigen::Matrix<double, kInput, kHidden> out_w = Eigen::Matrix<double, kInput, kHidden>::Zero();
  Eigen::Matrix<double, kInput, 1> out_b = Eigen::Matrix<double, kInput, 1>::Zero();
  // Residual over constant velocity: each emitted increment is out_w·h + out_b plus this gain
  // times the newest input increment (0: plain network, 1: the network learns the correction to
  // the filtered constant-velocity forecast). Outside the trained range of speeds the forecast
  // then degrades to constant velocity instead of saturating the tanh units towards zero.
  double baseline_gain = 0.0;
};

using InputWindow = Eigen::Matrix<double, kInput, kWindow>;    // columns oldest -> newest
using OutputSequence = Eigen::Matrix<double, kInput, kSteps>;  // increments, step 1 -> kSteps

// Runs the network; deterministic and allocation-free.
class NetworkEvaluator {
 public:
  void run(const NetworkWeights& w, const InputWindow& x, OutputSequence* y);

 private:
  using Hidden = Eigen::Matrix<double, kHidden, 1>;
  template <int In>
  void step(const CellWeights<In>& w, const Eigen::Matrix<double, In, 1>& x, Hidden* h, Hidden* c);

  Eigen::Matrix<double, kGates, 1> z_;
  Hidden h_[kLayers];
  Hidden c_[kLayers];
};

}  // namespace hri::prediction::lstm
