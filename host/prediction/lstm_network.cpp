#include "prediction/lstm_network.hpp"

#include <cmath>

namespace hri::prediction::lstm {

template <int In>
void NetworkEvaluator::step(const CellWeights<In>& w, const Eigen::Matrix<double, In, 1>& x,
                            Hidden* h, Hidden* c) {
  z_.noalias() = w.b;
  z_.noalias() += w.wx * x;
  z_.noalias() += w.wh * (*h);
  // All gates with one vectorised exp: sigmoid(z) = 1 / (1 + e^-z), tanh(z) = 2 sigmoid(2z) - 1.
  // (Scalar std::exp/std::tanh per element cost more than the matrix products.)
  Eigen::Array<double, kGates, 1> a = z_.array();
  a.segment<kHidden>(2 * kHidden) *= 2.0;
  a = 1.0 / (1.0 + (-a).exp());
  const auto i = a.segment<kHidden>(0);
  const auto f = a.segment<kHidden>(kHidden);
  const auto g = 2.0 * a.segment<kHidden>(2 * kHidden) - 1.0;
  const auto o = a.segment<kHidden>(3 * kHidden);
  c->array() = f * c->array() + i * g;
  h->array() = o * (2.0 / (1.0 + (-2.0 * c->array()).exp()) - 1.0);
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
  const Eigen::Matrix<double, kInput, 1> baseline = w.baseline_gain * x.col(kWindow - 1);
  Eigen::Matrix<double, kInput, 1> u = x.col(kWindow - 1);
  for (int k = 0; k < kSteps; ++k) {
    step(w.dec0, u, &h_[0], &c_[0]);
    step(w.dec1, h_[0], &h_[1], &c_[1]);
    u.noalias() = w.out_b + baseline;
    u.noalias() += w.out_w * h_[1];
    y->col(k) = u;
  }
}

}  // namespace hri::prediction::lstm
