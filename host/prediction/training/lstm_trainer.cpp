#include "prediction/training/lstm_trainer.hpp"

#include <algorithm>
#include <cmath>

#include "prediction/lstm_predictor.hpp"
#include "prediction/observation_history.hpp"

namespace hri::prediction::training {

using Eigen::Map;
using Eigen::MatrixXd;
using lstm::kGates;
using lstm::kHidden;
using lstm::kInput;
using lstm::kSteps;
using lstm::kWindow;

namespace {

// splitmix64: the same random stream on every platform (std distributions are not specified).
std::uint64_t nextRandom(std::uint64_t* s) {
  std::uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t* s) {
  return (nextRandom(s) >> 11) * (1.0 / 9007199254740992.0);
}

constexpr int cellSize(int in) {
  return kGates * in + kGates * kHidden + kGates;
}
constexpr int kEnc0 = 0;
constexpr int kEnc1 = kEnc0 + cellSize(kInput);
constexpr int kDec0 = kEnc1 + cellSize(kHidden);
constexpr int kDec1 = kDec0 + cellSize(kInput);
constexpr int kOutW = kDec1 + cellSize(kHidden);
constexpr int kOutB = kOutW + kInput * kHidden;
constexpr int kTotal = kOutB + kInput;

struct CellParams {
  Map<const MatrixXd> wx, wh, b;
  CellParams(const double* p, int in)
      : wx(p, kGates, in),
        wh(p + kGates * in, kGates, kHidden),
        b(p + kGates * (in + kHidden), kGates, 1) {}
};
struct CellGrads {
  Map<MatrixXd> wx, wh, b;
  CellGrads(double* p, int in)
      : wx(p, kGates, in),
        wh(p + kGates * in, kGates, kHidden),
        b(p + kGates * (in + kHidden), kGates, 1) {}
};

struct CellCache {
  MatrixXd x, hprev, cprev, i, f, g, o, c, tc;
};

MatrixXd sigmoid(const MatrixXd& z) {
  return (1.0 / (1.0 + (-z.array()).exp())).matrix();
}

void cellForward(const CellParams& w, const MatrixXd& x, MatrixXd* h, MatrixXd* c, CellCache* k) {
  const int B = static_cast<int>(x.cols());
  MatrixXd z = w.wx * x + w.wh * (*h);
  z.colwise() += w.b.col(0);
  k->x = x;
  k->hprev = *h;
  k->cprev = *c;
  k->i = sigmoid(z.topRows(kHidden));
  k->f = sigmoid(z.middleRows(kHidden, kHidden));
  k->g = z.middleRows(2 * kHidden, kHidden).array().tanh().matrix();
  k->o = sigmoid(z.bottomRows(kHidden));
  k->c = (k->f.array() * c->array() + k->i.array() * k->g.array()).matrix();
  k->tc = k->c.array().tanh().matrix();
  *c = k->c;
  *h = (k->o.array() * k->tc.array()).matrix();
  (void)B;
}

// dh, dc: gradients w.r.t. this step's h and c; replaced by those w.r.t. h_prev and c_prev.
void cellBackward(const CellParams& w, const CellCache& k, CellGrads* g, MatrixXd* dh, MatrixXd* dc,
                  MatrixXd* dx) {
  const auto one = 1.0;
  MatrixXd dct = (dc->array() + dh->array() * k.o.array() * (one - k.tc.array().square())).matrix();
  MatrixXd dz(kGates, k.x.cols());
  dz.topRows(kHidden) = (dct.array() * k.g.array() * k.i.array() * (one - k.i.array())).matrix();
  dz.middleRows(kHidden, kHidden) =
      (dct.array() * k.cprev.array() * k.f.array() * (one - k.f.array())).matrix();
  dz.middleRows(2 * kHidden, kHidden) =
      (dct.array() * k.i.array() * (one - k.g.array().square())).matrix();
  dz.bottomRows(kHidden) =
      (dh->array() * k.tc.array() * k.o.array() * (one - k.o.array())).matrix();
  g->wx.noalias() += dz * k.x.transpose();
  g->wh.noalias() += dz * k.hprev.transpose();
  g->b.col(0) += dz.rowwise().sum();
  *dx = w.wx.transpose() * dz;
  *dh = w.wh.transpose() * dz;
  *dc = (dct.array() * k.f.array()).matrix();
}

}  // namespace

struct LstmTrainer::Forward {
  int B = 0;
  CellCache enc[2][kWindow];
  CellCache dec[2][kSteps];
  MatrixXd y[kSteps];    // increments (3 x B)
  MatrixXd pos[kSteps];  // cumulative positions (3 x B)
};

int LstmTrainer::parameterCount() {
  return kTotal;
}

LstmTrainer::LstmTrainer(const TrainerConfig& config)
    : config_(config),
      theta_(kTotal),
      adam_m_(Eigen::VectorXd::Zero(kTotal)),
      adam_v_(Eigen::VectorXd::Zero(kTotal)),
      rng_state_(config.seed) {
  const double a = 1.0 / std::sqrt(static_cast<double>(kHidden));
  for (int i = 0; i < kTotal; ++i) theta_[i] = (2.0 * uniform01(&rng_state_) - 1.0) * a;
  // Forget-gate biases at 1 (remember by default); output bias at zero.
  for (int base : {kEnc0 + kGates * (kInput + kHidden), kEnc1 + kGates * (kHidden + kHidden),
                   kDec0 + kGates * (kInput + kHidden), kDec1 + kGates * (kHidden + kHidden)}) {
    theta_.segment(base, kGates).setZero();
    theta_.segment(base + kHidden, kHidden).setOnes();
  }
  theta_.segment(kOutB, kInput).setZero();
}

lstm::NetworkWeights LstmTrainer::toNetwork() const {
  lstm::NetworkWeights w;
  auto cell = [&](int off, auto& c, int in) {
    CellParams p(theta_.data() + off, in);
    c.wx = p.wx;
    c.wh = p.wh;
    c.b = p.b;
  };
  cell(kEnc0, w.enc0, kInput);
  cell(kEnc1, w.enc1, kHidden);
  cell(kDec0, w.dec0, kInput);
  cell(kDec1, w.dec1, kHidden);
  w.out_w = Map<const MatrixXd>(theta_.data() + kOutW, kInput, kHidden);
  w.out_b = Map<const MatrixXd>(theta_.data() + kOutB, kInput, 1);
  w.baseline_gain = config_.baseline_gain;
  return w;
}

void LstmTrainer::fromNetwork(const lstm::NetworkWeights& w) {
  auto cell = [&](int off, const auto& c, int in) {
    CellGrads p(theta_.data() + off, in);
    p.wx = c.wx;
    p.wh = c.wh;
    p.b = c.b;
  };
  cell(kEnc0, w.enc0, kInput);
  cell(kEnc1, w.enc1, kHidden);
  cell(kDec0, w.dec0, kInput);
  cell(kDec1, w.dec1, kHidden);
  Map<MatrixXd>(theta_.data() + kOutW, kInput, kHidden) = w.out_w;
  Map<MatrixXd>(theta_.data() + kOutB, kInput, 1) = w.out_b;
  config_.baseline_gain = w.baseline_gain;
}

void LstmTrainer::runForward(const std::vector<const TrainingSample*>& batch, Forward* f) const {
  const int B = static_cast<int>(batch.size());
  f->B = B;
  const CellParams enc0(theta_.data() + kEnc0, kInput), enc1(theta_.data() + kEnc1, kHidden);
  const CellParams dec0(theta_.data() + kDec0, kInput), dec1(theta_.data() + kDec1, kHidden);
  const Map<const MatrixXd> out_w(theta_.data() + kOutW, kInput, kHidden);
  const Map<const MatrixXd> out_b(theta_.data() + kOutB, kInput, 1);
  MatrixXd h[2], c[2];
  for (int l = 0; l < 2; ++l) h[l] = c[l] = MatrixXd::Zero(kHidden, B);
  MatrixXd x(kInput, B);
  for (int t = 0; t < kWindow; ++t) {
    for (int b = 0; b < B; ++b) x.col(b) = batch[b]->x.col(t);
    cellForward(enc0, x, &h[0], &c[0], &f->enc[0][t]);
    cellForward(enc1, h[0], &h[1], &c[1], &f->enc[1][t]);
  }
  MatrixXd u = x;  // the newest input increment starts the decoder
  // Constant w.r.t. the parameters: the gradient through y is unchanged.
  const MatrixXd baseline = config_.baseline_gain * x;
  for (int k = 0; k < kSteps; ++k) {
    cellForward(dec0, u, &h[0], &c[0], &f->dec[0][k]);
    cellForward(dec1, h[0], &h[1], &c[1], &f->dec[1][k]);
    f->y[k] = out_w * h[1] + baseline;
    f->y[k].colwise() += out_b.col(0);
    f->pos[k] = k == 0 ? f->y[k] : MatrixXd(f->pos[k - 1] + f->y[k]);
    u = f->y[k];
  }
}

void LstmTrainer::forward(const lstm::InputWindow& x, lstm::OutputSequence* y) const {
  TrainingSample s;
  s.x = x;
  s.target.setZero();
  Forward f;
  runForward({&s}, &f);
  for (int k = 0; k < kSteps; ++k) y->col(k) = f.y[k].col(0);
}

double LstmTrainer::lossAndGradient(const std::vector<const TrainingSample*>& batch,
                                    Eigen::VectorXd* grad) const {
  if (batch.empty()) return 0.0;
  Forward f;
  runForward(batch, &f);
  const int B = f.B;
  const double norm = 1.0 / (static_cast<double>(B) * kSteps * kInput);
  const double d = config_.huber_delta;
  double loss = 0.0;
  MatrixXd dpos[kSteps];
  for (int k = 0; k < kSteps; ++k) {
    dpos[k].resize(kInput, B);
    for (int b = 0; b < B; ++b) {
      for (int a = 0; a < kInput; ++a) {
        const double r = f.pos[k](a, b) - batch[b]->target(a, k);
        const double ar = std::abs(r);
        loss += ar <= d ? 0.5 * r * r : d * (ar - 0.5 * d);
        dpos[k](a, b) = std::clamp(r, -d, d) * norm;
      }
    }
  }
  loss *= norm;
  if (grad == nullptr) return loss;
  grad->setZero(kTotal);
  const CellParams enc0(theta_.data() + kEnc0, kInput), enc1(theta_.data() + kEnc1, kHidden);
  const CellParams dec0(theta_.data() + kDec0, kInput), dec1(theta_.data() + kDec1, kHidden);
  const Map<const MatrixXd> out_w(theta_.data() + kOutW, kInput, kHidden);
  CellGrads genc0(grad->data() + kEnc0, kInput), genc1(grad->data() + kEnc1, kHidden);
  CellGrads gdec0(grad->data() + kDec0, kInput), gdec1(grad->data() + kDec1, kHidden);
  Map<MatrixXd> gout_w(grad->data() + kOutW, kInput, kHidden);
  Map<MatrixXd> gout_b(grad->data() + kOutB, kInput, 1);
  MatrixXd dh[2], dc[2];
  for (int l = 0; l < 2; ++l) dh[l] = dc[l] = MatrixXd::Zero(kHidden, B);
  MatrixXd du_next = MatrixXd::Zero(kInput, B), cum = MatrixXd::Zero(kInput, B), dx;
  for (int k = kSteps - 1; k >= 0; --k) {
    cum += dpos[k];  // every later position includes this increment
    const MatrixXd dy = cum + du_next;
    gout_w.noalias() += dy * f.dec[1][k].o.cwiseProduct(f.dec[1][k].tc).transpose();
    gout_b.col(0) += dy.rowwise().sum();
    dh[1].noalias() += out_w.transpose() * dy;
    cellBackward(dec1, f.dec[1][k], &gdec1, &dh[1], &dc[1], &dx);
    dh[0] += dx;
    cellBackward(dec0, f.dec[0][k], &gdec0, &dh[0], &dc[0], &du_next);
  }
  for (int t = kWindow - 1; t >= 0; --t) {
    cellBackward(enc1, f.enc[1][t], &genc1, &dh[1], &dc[1], &dx);
    dh[0] += dx;
    cellBackward(enc0, f.enc[0][t], &genc0, &dh[0], &dc[0], &dx);
  }
  return loss;
}

double LstmTrainer::meanLoss(const std::vector<TrainingSample>& samples) const {
  double sum = 0.0;
  size_t n = 0;
  std::vector<const TrainingSample*> batch;
  for (size_t i = 0; i < samples.size(); i += 256) {
    batch.clear();
    for (size_t j = i; j < std::min(samples.size(), i + 256); ++j) batch.push_back(&samples[j]);
    sum += lossAndGradient(batch, nullptr) * static_cast<double>(batch.size());
    n += batch.size();
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double LstmTrainer::trainEpoch(const std::vector<TrainingSample>& samples) {
  std::vector<size_t> order(samples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size(); i > 1; --i) {  // Fisher-Yates with our own generator
    std::swap(order[i - 1], order[nextRandom(&rng_state_) % i]);
  }
  const double lr = config_.learning_rate * std::pow(config_.lr_decay, epoch_);
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  Eigen::VectorXd grad;
  std::vector<const TrainingSample*> batch;
  double sum = 0.0;
  size_t seen = 0;
  int batches = 0;
  for (size_t i = 0; i < order.size(); i += static_cast<size_t>(config_.batch)) {
    if (config_.max_batches_per_epoch > 0 && batches >= config_.max_batches_per_epoch) break;
    batch.clear();
    for (size_t j = i; j < std::min(order.size(), i + config_.batch); ++j) {
      batch.push_back(&samples[order[j]]);
    }
    sum += lossAndGradient(batch, &grad) * static_cast<double>(batch.size());
    seen += batch.size();
    ++batches;
    const double gn = grad.norm();
    if (gn > config_.grad_clip) grad *= config_.grad_clip / gn;
    ++adam_t_;
    adam_m_ = b1 * adam_m_ + (1 - b1) * grad;
    adam_v_ = b2 * adam_v_ + (1 - b2) * grad.cwiseProduct(grad);
    const double c1 = 1.0 - std::pow(b1, static_cast<double>(adam_t_));
    const double c2 = 1.0 - std::pow(b2, static_cast<double>(adam_t_));
    theta_.array() -= lr * (adam_m_.array() / c1) / ((adam_v_.array() / c2).sqrt() + eps);
  }
  ++epoch_;
  return seen ? sum / static_cast<double>(seen) : 0.0;
}

double incrementScale(const std::vector<HandTrajectory>& data) {
  const std::vector<TrainingSample> raw = buildSamples(data, 1.0);
  double ss = 0.0;
  size_t n = 0;
  for (const TrainingSample& s : raw) {
    ss += s.x.squaredNorm();
    n += static_cast<size_t>(s.x.size());
  }
  return n ? std::max(std::sqrt(ss / static_cast<double>(n)), 1e-4) : 0.01;
}

std::vector<TrainingSample> buildSamples(const std::vector<HandTrajectory>& data, double scale_m,
                                         double spacing_s) {
  std::vector<TrainingSample> out;
  ObservationHistory history;
  lstm::EncodedInput in;
  for (const HandTrajectory& traj : data) {
    history.reset();
    double last = -1e300;
    for (size_t n = 0; n < traj.t.size(); ++n) {
      history.observe(traj.t[n], traj.p[n], traj.valid[n] != 0);
      if (!traj.valid[n]) continue;
      if (traj.t[n] + kSteps * lstm::kGridS > traj.t.back() + 1e-9) break;
      if (traj.t[n] - last < spacing_s) continue;
      if (!lstm::encodeHistory(history, scale_m, &in)) continue;
      last = traj.t[n];
      TrainingSample s;
      s.x = in.x;
      bool ok = true;
      for (int k = 0; k < kSteps && ok; ++k) {
        Eigen::Vector3d truth;
        ok = interpolateRaw(traj, in.t_ref + (k + 1) * lstm::kGridS, &truth);
        s.target.col(k) = (truth - in.anchor) / scale_m;
      }
      if (ok) out.push_back(s);
    }
  }
  return out;
}

std::vector<HandTrajectory> resampleToRate(const std::vector<HandTrajectory>& data, double rate_hz,
                                           std::uint64_t seed) {
  std::vector<HandTrajectory> out;
  const double step = 1.0 / rate_hz;
  std::uint64_t state = seed;
  for (const HandTrajectory& traj : data) {
    if (traj.t.size() < 2) continue;
    const double native = (traj.t.back() - traj.t.front()) / static_cast<double>(traj.t.size() - 1);
    const double phase = step * uniform01(&state);
    if (native > 0.75 * step) continue;  // not faster than the target rate
    HandTrajectory r{traj.name + "@" + std::to_string(static_cast<int>(rate_hz)) + "Hz",
                     traj.person,
                     traj.task,
                     {},
                     {},
                     {}};
    size_t i = 0;
    for (double g = traj.t.front() + phase; g <= traj.t.back(); g += step) {
      while (i + 1 < traj.t.size() && std::abs(traj.t[i + 1] - g) <= std::abs(traj.t[i] - g)) ++i;
      if (!r.t.empty() && traj.t[i] <= r.t.back()) continue;  // a gap longer than the step
      r.t.push_back(traj.t[i]);
      r.p.push_back(traj.p[i]);
      r.valid.push_back(traj.valid[i]);
    }
    if (r.t.size() >= 2) out.push_back(std::move(r));
  }
  return out;
}

}  // namespace hri::prediction::training
