// The Kalman baselines (kcv, ca, imm), the measurement-noise estimate they are set from, and the
// factory's per-source windows.
#include "prediction/kalman_predictors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "prediction/measurement_noise.hpp"
#include "prediction/predictor_factory.hpp"

namespace hri::prediction {
namespace {

constexpr MotionModel kCv[] = {MotionModel::kConstantVelocity};
constexpr MotionModel kImm[] = {MotionModel::kStationary, MotionModel::kConstantVelocity,
                                MotionModel::kConstantAcceleration};

// Deterministic Gaussian noise (Box-Muller over splitmix64).
struct Noise {
  std::uint64_t s = 7;
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return ((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
  }
  double gauss() {
    const double u = std::max(uniform(), 1e-300), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
};

TEST(KinematicKalman, ConstantVelocityFilterTracksALineAtAnIrregularRate) {
  KalmanNoise n;
  n.measurement_sigma_m = 0.001;
  KinematicKalmanPredictor p("kcv", kCv, 1, n);
  const Eigen::Vector3d v(0.5, -0.2, 0.1);
  double t = 0.0;
  for (int i = 0; i < 200; ++i) {
    t += (i % 3 == 0) ? 0.004 : 0.013;  // 4-13 ms steps
    p.observe(t, Eigen::Vector3d(0.1, 0.2, 0.3) + v * t, true);
  }
  Eigen::Vector3d out[5];
  ASSERT_TRUE(p.predict(0.1, 5, out));
  const Eigen::Vector3d truth = Eigen::Vector3d(0.1, 0.2, 0.3) + v * (t + 0.5);
  EXPECT_LT((out[4] - truth).norm(), 1e-3);
}

TEST(KinematicKalman, ImmPrefersTheModelThatExplainsTheMotion) {
  KalmanNoise n;
  n.measurement_sigma_m = 0.002;
  Noise noise;
  KinematicKalmanPredictor still("imm", kImm, 3, n), moving("imm", kImm, 3, n);
  for (int i = 0; i < 180; ++i) {  // 2 s at 90 Hz
    const double t = i / 90.0;
    const Eigen::Vector3d e(noise.gauss(), noise.gauss(), noise.gauss());
    still.observe(t, Eigen::Vector3d(0.4, 0.0, 0.8) + 0.002 * e, true);
    moving.observe(t, Eigen::Vector3d(0.4 + 0.8 * t, 0.0, 0.8) + 0.002 * e, true);
  }
  EXPECT_GT(still.modelProbability(0), 0.5);                                // stationary
  EXPECT_GT(moving.modelProbability(1) + moving.modelProbability(2), 0.9);  // moving models
  Eigen::Vector3d out[5];
  ASSERT_TRUE(moving.predict(0.1, 5, out));
  EXPECT_NEAR(out[4].x(), 0.4 + 0.8 * (179 / 90.0 + 0.5), 0.03);
  ASSERT_TRUE(still.predict(0.1, 5, out));
  EXPECT_LT((out[4] - Eigen::Vector3d(0.4, 0.0, 0.8)).norm(), 0.005);
}

TEST(KinematicKalman, GatesACameraJumpAndRefusesStaleOrBadRequests) {
  KalmanNoise n;
  n.measurement_sigma_m = 0.002;
  KinematicKalmanPredictor p("imm", kImm, 3, n);
  Eigen::Vector3d out[3];
  EXPECT_FALSE(p.predict(0.1, 3, out));  // no history
  for (int i = 0; i < 30; ++i) p.observe(i / 15.0, Eigen::Vector3d(0.3, 0.1, 0.7), true);
  p.observe(30 / 15.0, Eigen::Vector3d(0.3, 0.1, 0.83), true);  // a 13 cm depth jump
  ASSERT_TRUE(p.predict(0.1, 3, out));
  EXPECT_LT((out[2] - Eigen::Vector3d(0.3, 0.1, 0.7)).norm(), 0.005);
  EXPECT_FALSE(p.predict(0.0, 3, out));
  EXPECT_FALSE(p.predict(0.1, 0, out));
  EXPECT_FALSE(p.predict(0.1, 3, nullptr));
  p.observe(2.5, Eigen::Vector3d::Zero(), false);  // 0.43 s without a detection
  EXPECT_FALSE(p.predict(0.1, 3, out));
}

TEST(MeasurementNoise, RecoversTheSigmaOfWhiteNoiseOnMotion) {
  Noise noise;
  HandTrajectory tr;
  for (int i = 0; i < 3000; ++i) {
    const double t = i / 90.0 + 0.002 * (i % 2);  // slightly irregular
    tr.t.push_back(t);
    tr.p.push_back(Eigen::Vector3d(0.3 * std::sin(t), 0.2 * t, 0.5) +
                   0.0015 * Eigen::Vector3d(noise.gauss(), noise.gauss(), noise.gauss()));
    tr.valid.push_back(i % 50 == 7 ? 0 : 1);
  }
  tr.p[100].x() += 0.1;  // a single jump does not move a median-based estimate
  const SourceNoise n = estimateMeasurementNoise({tr});
  EXPECT_NEAR(n.sigma_m, 0.0015, 0.0002);
  EXPECT_GT(n.rms_m, n.sigma_m);  // the jump counts in the RMS
  EXPECT_NEAR(n.median_step_s, 1 / 90.0, 0.003);
  EXPECT_EQ(estimateMeasurementNoise({}).sigma_m, 0.0);
}

TEST(PredictorFactory, SetsTheFiltersFromTheSourceNoise) {
  SourceNoise reference{kReferenceSigmaM, 0.0, kReferenceStepS, 1};
  EXPECT_NEAR(fitWindowScale(reference), 1.0, 1e-12);
  EXPECT_NEAR(fitWindowScale(SourceNoise{}), 1.0, 1e-12);  // unknown: the tuned windows
  SourceNoise clean{0.0003, 0.0, 1 / 90.0, 1};
  EXPECT_LT(fitWindowScale(clean), 0.5);  // clean fast tracking: a much shorter window
  PredictorOptions o;
  o.noise = clean;
  std::string err;
  for (const char* name : {"kcv", "imm", "ca"}) {
    auto p = makePredictor(name, nullptr, &err, o);
    ASSERT_NE(p, nullptr) << err;
    EXPECT_DOUBLE_EQ(static_cast<KinematicKalmanPredictor&>(*p).noise().measurement_sigma_m,
                     0.0003);
  }
}

}  // namespace
}  // namespace hri::prediction
