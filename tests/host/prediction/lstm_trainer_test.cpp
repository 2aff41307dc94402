#include "prediction/training/lstm_trainer.hpp"

#include <gtest/gtest.h>

#include "prediction/lstm_weights_file.hpp"
#include "prediction/predictor_factory.hpp"

namespace hri::prediction::training {
namespace {

std::vector<TrainingSample> randomSamples(int n, unsigned seed) {
  std::srand(seed);
  std::vector<TrainingSample> s(static_cast<size_t>(n));
  for (auto& x : s) {
    x.x = lstm::InputWindow::Random();
    // Learnable: keep moving with the newest increment.
    for (int k = 0; k < lstm::kSteps; ++k) x.target.col(k) = (k + 1) * x.x.col(lstm::kWindow - 1);
  }
  return s;
}

class LstmTrainerGain : public ::testing::TestWithParam<double> {};

// Plain network (gain 0) and residual over constant velocity (gain 1).
TEST_P(LstmTrainerGain, GradientMatchesFiniteDifferences) {
  TrainerConfig c;
  c.huber_delta = 100.0;  // quadratic region: smooth loss for the check
  c.baseline_gain = GetParam();
  LstmTrainer t(c);
  const auto samples = randomSamples(3, 1);
  std::vector<const TrainingSample*> batch;
  for (const auto& s : samples) batch.push_back(&s);
  Eigen::VectorXd g;
  t.lossAndGradient(batch, &g);
  const Eigen::VectorXd theta = t.parameters();
  const double h = 1e-6;
  int checked = 0;
  // Every 101st parameter (all cells) plus a stride through the output layer at the end.
  std::vector<int> indices;
  const int n = LstmTrainer::parameterCount();
  for (int i = 0; i < n; i += 101) indices.push_back(i);
  for (int i = n - 75; i < n; i += 4) indices.push_back(i);
  indices.push_back(n - 1);
  for (int i : indices) {
    Eigen::VectorXd tp = theta, tm = theta;
    tp[i] += h;
    tm[i] -= h;
    t.setParameters(tp);
    const double lp = t.lossAndGradient(batch, nullptr);
    t.setParameters(tm);
    const double lm = t.lossAndGradient(batch, nullptr);
    const double fd = (lp - lm) / (2 * h);
    EXPECT_NEAR(g[i], fd, 1e-6 + 1e-4 * std::abs(fd)) << "parameter " << i;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

INSTANTIATE_TEST_SUITE_P(Gains, LstmTrainerGain, ::testing::Values(0.0, 1.0));

TEST(LstmTrainer, ResidualGainAddsConstantVelocityToTheOutput) {
  TrainerConfig c0, c1;
  c1.baseline_gain = 1.0;
  LstmTrainer plain(c0), residual(c1);  // same seed: same parameters
  ASSERT_EQ(plain.parameters(), residual.parameters());
  const lstm::InputWindow x = lstm::InputWindow::Random();
  lstm::OutputSequence a, b;
  plain.forward(x, &a);
  residual.forward(x, &b);
  // The first emitted increment differs exactly by the newest input increment; later ones also
  // through the fed-back input, so only the first is checked exactly.
  EXPECT_LT((b.col(0) - a.col(0) - x.col(lstm::kWindow - 1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(residual.toNetwork().baseline_gain, 1.0);
  LstmTrainer back(c0);
  back.fromNetwork(residual.toNetwork());
  lstm::OutputSequence d;
  back.forward(x, &d);
  EXPECT_LT((d - b).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(LstmTrainer, SameSeedSameWeightsAndTrainingReducesLoss) {
  TrainerConfig c;
  c.seed = 42;
  c.batch = 8;
  c.learning_rate = 1e-2;
  const auto samples = randomSamples(32, 2);
  LstmTrainer a(c), b(c);
  EXPECT_EQ(a.parameters(), b.parameters());
  const double before = a.meanLoss(samples);
  for (int e = 0; e < 5; ++e) {
    a.trainEpoch(samples);
    b.trainEpoch(samples);
  }
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_LT(a.meanLoss(samples), 0.9 * before);
  c.seed = 43;
  LstmTrainer d(c);
  EXPECT_NE(d.parameters(), LstmTrainer(TrainerConfig{}).parameters());
}

TEST(LstmTrainer, SmokeTrainsOnRealWindows) {
  const auto r = loadHumanAssembly(HRI_SOURCE_DIR "/tests/data/human-assembly", 15.0);
  ASSERT_TRUE(r.ok) << r.error;
  const std::vector<HandTrajectory> one{r.trajectories[0]};
  const double scale = incrementScale(one);
  EXPECT_GT(scale, 1e-4);
  auto samples = buildSamples(one, scale);
  ASSERT_GT(samples.size(), 500u);
  samples.resize(192);  // a smoke test: a few batches of real windows
  TrainerConfig c;
  c.max_batches_per_epoch = 3;
  LstmTrainer t(c);
  const double before = t.meanLoss(samples);
  for (int e = 0; e < 3; ++e) t.trainEpoch(samples);
  EXPECT_LT(t.meanLoss(samples), before);
}

TEST(LstmInference, MatchesTheTrainerForwardPass) {
  lstm::ModelFile model;
  const lstm::LoadResult r =
      lstm::loadModelFile(std::string(HRI_SOURCE_DIR) + "/" + kShippedWeightsRelativePath, &model);
  ASSERT_TRUE(r.ok) << r.error;
  LstmTrainer t(TrainerConfig{});
  t.fromNetwork(model.weights);
  lstm::NetworkEvaluator eval;
  double worst = 0.0;
  for (const auto& s : randomSamples(20, 3)) {
    lstm::OutputSequence a, b;
    t.forward(s.x * 3.0, &a);
    eval.run(model.weights, s.x * 3.0, &b);
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);
  // And for the trainer's own random initial weights.
  LstmTrainer fresh(TrainerConfig{});
  const lstm::NetworkWeights w = fresh.toNetwork();
  lstm::OutputSequence a, b;
  const lstm::InputWindow x = lstm::InputWindow::Random();
  fresh.forward(x, &a);
  eval.run(w, x, &b);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(a.cwiseAbs().maxCoeff(), 1e-6);  // not trivially zero
  // The same with the residual-over-constant-velocity output.
  TrainerConfig rc;
  rc.baseline_gain = 1.0;
  LstmTrainer residual(rc);
  residual.forward(x, &a);
  eval.run(residual.toNetwork(), x, &b);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace hri::prediction::training
