#include "prediction/lstm_predictor.hpp"

#include <gtest/gtest.h>

#include "prediction/predictor_evaluation.hpp"
#include "prediction/predictor_factory.hpp"
#include "support/allocation_counter.hpp"

namespace hri::prediction {
namespace {

lstm::ModelFile shippedModel() {
  lstm::ModelFile m;
  const auto r =
      lstm::loadModelFile(std::string(HRI_SOURCE_DIR) + "/" + kShippedWeightsRelativePath, &m);
  EXPECT_TRUE(r.ok) << r.error;
  return m;
}

TEST(ShippedWeights, CarryTrainingMetadataAndValidatedRadii) {
  const lstm::ModelFile m = shippedModel();
  for (const char* key : {"data", "split", "seed", "rate_hz", "normalisation", "command"}) {
    EXPECT_TRUE(m.meta.count(key)) << key;
  }
  for (const char* name : {"lstm", "cv", "ca", "zero"}) {
    ASSERT_TRUE(m.uncertainty_p95.count(name)) << name;
    const auto& r = m.uncertainty_p95.at(name);
    ASSERT_EQ(r.size(), static_cast<size_t>(lstm::kSteps));
    for (double v : r) EXPECT_GT(v, 0.0);
  }
  LstmPredictor p(m);
  EXPECT_DOUBLE_EQ(p.uncertaintyRadius(4), m.uncertainty_p95.at("lstm")[4]);
}

TEST(LstmPredictor, PredictsRealMotionOfTheHeldOutPersonSensibly) {
  const lstm::ModelFile m = shippedModel();
  const auto data = loadHumanAssembly(HRI_SOURCE_DIR "/tests/data/human-assembly", 15.0);
  ASSERT_TRUE(data.ok) << data.error;
  std::vector<HandTrajectory> held_out;
  for (const auto& t : data.trajectories) {
    if (t.person == "Human2" && t.task == "Task1" && t.name.find("trial1") != std::string::npos) {
      held_out.push_back(t);
    }
  }
  ASSERT_EQ(held_out.size(), 2u);  // both wrists
  LstmPredictor lstm(m);
  ConstantVelocityPredictor cv;
  EvaluationConfig c;
  const PredictorScores s = evaluatePredictor(lstm, held_out, c);
  const PredictorScores v = evaluatePredictor(cv, held_out, c);
  EXPECT_EQ(s.failures, 0u);
  EXPECT_GT(s.instants, 1000u);
  // A trained network on unseen motion: centimetre-level, and better than extrapolating noise.
  EXPECT_LT(s.ade[4], 0.05);
  EXPECT_LT(s.ade[4], v.ade[4]);
}

TEST(LstmPredictor, IsDeterministicAndAllocationFree) {
  const lstm::ModelFile m = shippedModel();
  LstmPredictor a(m), b(m);
  ConstantVelocityPredictor cv;
  ZeroVelocityPredictor zero;
  ConstantAccelerationKalmanPredictor ca;
  ReachBoundPredictor reach;
  std::string err;
  auto imm = makePredictor("imm", &m, &err), kcv = makePredictor("kcv", &m, &err);
  auto cover = makePredictor("lstm+imm", &m, &err);
  std::vector<HandPredictor*> all{&a,     &b,        &cv,       &zero,      &ca,
                                  &reach, imm.get(), kcv.get(), cover.get()};
  Eigen::Vector3d out[9][10];
  {
    hri::test::ScopedAllocationCounter counter;
    for (int i = 0; i <= 30; ++i) {
      const double t = i / 15.0;
      const Eigen::Vector3d p(0.2 + 0.1 * std::sin(t), 0.05 * t, 0.8);
      for (HandPredictor* h : all) h->observe(t, p, true);
    }
    for (size_t j = 0; j < all.size(); ++j) ASSERT_TRUE(all[j]->predict(0.1, 10, out[j])) << j;
    EXPECT_EQ(counter.count().allocations, 0u);
  }
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(out[0][k], out[1][k]);
    EXPECT_TRUE(out[0][k].allFinite());
  }
  // Other dt: the same trajectory sampled at 0.05 s agrees at the shared times.
  Eigen::Vector3d fine[20];
  ASSERT_TRUE(a.predict(0.05, 20, fine));
  for (int k = 0; k < 10; ++k) EXPECT_LT((fine[2 * k + 1] - out[0][k]).norm(), 1e-12);
  // Longer than the trained horizon plus the staleness margin is refused.
  Eigen::Vector3d longer[kMaxPredictionSteps];
  EXPECT_FALSE(a.predict(0.1, kMaxPredictionSteps, longer));
}

// No silent fallback at high rates: at 240 Hz (and 10 Hz) the network itself forecasts once the
// history spans its 1 s window, and its forecast of the same motion agrees across rates.
TEST(LstmPredictor, RunsTheNetworkAtAnyInputRate) {
  const lstm::ModelFile model = shippedModel();
  auto at = [](double t) { return Eigen::Vector3d(0.2 + 0.1 * std::sin(2 * t), 0.05 * t, 0.8); };
  Eigen::Vector3d ref[5];
  bool have_ref = false;
  for (const double rate : {240.0, 120.0, 90.0, 30.0, 10.0}) {
    LstmPredictor p(model);
    const int n = static_cast<int>(2.0 * rate);
    for (int i = 0; i <= n; ++i) p.observe(i / rate, at(i / rate), true);
    Eigen::Vector3d out[5];
    ASSERT_TRUE(p.predict(0.1, 5, out)) << rate << " Hz";
    EXPECT_FALSE(p.usedFallback()) << rate << " Hz";
    if (!have_ref) {
      for (int k = 0; k < 5; ++k) ref[k] = out[k];
      have_ref = true;
    }
    for (int k = 0; k < 5; ++k) EXPECT_LT((out[k] - ref[k]).norm(), 0.01) << rate << " Hz";
  }
}

TEST(LstmPredictor, ForecastsWithConstantVelocityUntilItHasOneSecondOfHistory) {
  const lstm::ModelFile model = shippedModel();
  LstmPredictor p(model);
  ConstantVelocityPredictor cv;
  Eigen::Vector3d out[5], ref[5];
  // A hand that just came into view, moving at 1 m/s along x: 6 frames (0.33 s) of history.
  auto at = [](int i) { return Eigen::Vector3d(0.2 + i / 15.0, 0, 0.8); };
  for (int i = 0; i < 6; ++i) {
    p.observe(i / 15.0, at(i), true);
    cv.observe(i / 15.0, at(i), true);
  }
  ASSERT_TRUE(p.predict(0.1, 5, out));
  EXPECT_TRUE(p.usedFallback());
  ASSERT_TRUE(cv.predict(0.1, 5, ref));
  for (int k = 0; k < 5; ++k) EXPECT_LT((out[k] - ref[k]).norm(), 1e-12) << k;
  // ... with the constant-velocity radii of the model file, not the LSTM's.
  ASSERT_TRUE(model.uncertainty_p95.count("cv"));
  EXPECT_DOUBLE_EQ(p.uncertaintyRadius(4), model.uncertainty_p95.at("cv")[4]);
  // A single frame is too little for either.
  LstmPredictor fresh(model);
  fresh.observe(0.0, at(0), true);
  EXPECT_FALSE(fresh.predict(0.1, 5, out));
  // With a full second the network itself forecasts.
  for (int i = 6; i < 20; ++i) p.observe(i / 15.0, Eigen::Vector3d(0.6, 0, 0.8), true);
  EXPECT_TRUE(p.predict(0.1, 5, out));
  EXPECT_FALSE(p.usedFallback());
  EXPECT_DOUBLE_EQ(p.uncertaintyRadius(4), model.uncertainty_p95.at("lstm")[4]);
  // A hand at rest stays (nearly) at rest.
  for (int i = 20; i < 40; ++i) p.observe(i / 15.0, Eigen::Vector3d(0.6, 0, 0.8), true);
  ASSERT_TRUE(p.predict(0.1, 5, out));
  EXPECT_LT((out[4] - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 0.02);
}

TEST(PredictorFactory, BuildsByNameAndRejectsUnknown) {
  const lstm::ModelFile m = shippedModel();
  std::string err;
  for (const char* n : {"lstm", "cv", "ca", "zero", "reach"}) {
    auto p = makePredictor(n, &m, &err);
    ASSERT_NE(p, nullptr) << n;
    EXPECT_STREQ(p->name(), n);
  }
  EXPECT_DOUBLE_EQ(makePredictor("cv", &m, &err)->uncertaintyRadius(2),
                   m.uncertainty_p95.at("cv")[2]);
  EXPECT_EQ(makePredictor("lstm", nullptr, &err), nullptr);
  EXPECT_EQ(makePredictor("kalman", &m, &err), nullptr);
  EXPECT_NE(err.find("unknown predictor 'kalman'"), std::string::npos);
  // The worst-case reach mode with an explicit cap (metres) or none.
  auto capped = makePredictor("reach:0.5", &m, &err);
  ASSERT_NE(capped, nullptr) << err;
  EXPECT_DOUBLE_EQ(capped->uncertaintyRadius(19), 0.5);
  auto uncapped = makePredictor("reach:inf", &m, &err);
  ASSERT_NE(uncapped, nullptr) << err;
  EXPECT_NEAR(uncapped->uncertaintyRadius(19), 0.05 + 2.0 * 2.0, 1e-12);
  for (const char* bad : {"reach:", "reach:0.01", "reach:abc", "reach:0.5m", "reach:nan"}) {
    EXPECT_EQ(makePredictor(bad, &m, &err), nullptr) << bad;
    EXPECT_NE(err.find("reach cap"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace hri::prediction
