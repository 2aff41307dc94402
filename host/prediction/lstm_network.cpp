#include "prediction/lstm_network.hpp"

#include <cmath>

namespace hri::prediction::lstm {

namespace {
inline double sigmoid(double v) { return 1.0 / (1.0 + std::exp(-v)); }
}  // namespace

template <int In>
void NetworkEvaluator::step(const CellWeights<In>& w, const Eigen::Matrix<double, In, 1>& x,
                            Hidden* h, Hidden* c) {
  z_.noalias() = w.b;
  z_.noalias() += w.wx * x;
  z_.noalias() += w.wh * (*h);
  for (int j = 0; j < kHidden; ++j) {
    const double i = sigmoid(z_[j]);
    const double f = sigmoid(z_[kHidden + j]);
    const double g = std::tanh(z_[2 * kHidden + j]);
    const double o = sigmoid(z_[3 * kHidden + j]);
    (*c)[j] = f * (*c)[j] + i * g;
    (*h)[j] = o * std::tanh((*c)[j]);
  }
}

void NetworkEvaluator::run(const NetworkWeights& w, const InputWindow& x, OutputSequence* y) {
  for (int l = 0; l < kLayers; ++l) {
    h_[l].setZero();
    c_[l].setZero();
  }
  for (int t = 0; t < kWindow; ++t) {
    step(w.enc0, Eigen::Matrix<double, kInput, 1>(x.col(t)), &h_[0], &c_[0]);
    step(w.enc1, h_[0], &h_[1], &c_[1]);
  }
  Eigen::Matrix<double, kInput, 1> u = x.col(kWindow - 1);
  for (int k = 0; k < kSteps; ++k) {
    step(w.dec0, u, &h_[0], &c_[0]);
    step(w.dec1, h_[0], &h_[1], &c_[1]);
    u.noalias() = w.out_b;
    u.noalias() += w.out_w * h_[1];
    y->col(k) = u;
  }
}

}  // namespace hri::prediction::lstm
