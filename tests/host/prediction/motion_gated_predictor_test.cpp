// The stationary/moving gate: noise alone keeps the rest expert, a reach switches to the moving
// expert within a fraction of a second, and back at rest the rest expert returns.
#include "prediction/motion_gated_predictor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "prediction/baseline_predictors.hpp"
#include "prediction/kalman_predictors.hpp"
#include "prediction/predictor_factory.hpp"
#include "support/allocation_counter.hpp"

namespace hri::prediction {
namespace {

constexpr double kSigma = 0.00163;  // human-assembly's estimated per-axis noise (m)
constexpr double kStep = 1.0 / 15.0;

MotionGatedPredictor zeroOrCv(const MotionGateConfig& c) {
  return MotionGatedPredictor("gate", std::make_unique<ZeroVelocityPredictor>(),
                              std::make_unique<ConstantVelocityPredictor>(), c);
}

MotionGateConfig noiseOnlyConfig(double k) {
  MotionGateConfig c;
  c.k_sigma = k;
  c.min_speed_mps = 0.0;  // the threshold is the noise's alone
  c.sigma_m = kSigma;
  c.step_s = kStep;
  return c;
}

TEST(MotionGatedPredictor, TheSpeedNoiseIsTheFittedVelocitysSpread) {
  // Per-axis velocity of the gate's own fit on white noise: its spread is what speedNoise says.
  const MotionGateConfig c = noiseOnlyConfig(4.0);
  ObservationHistory h;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, kSigma);
  double sum2 = 0.0;
  int count = 0;
  for (int i = 0; i < 6000; ++i) {
    const double t = i * kStep;
    h.observe(t, Eigen::Vector3d(0.3 + n(rng), 0.1 + n(rng), 0.8 + n(rng)), true);
    LineFit f;
    if (i > 10 && h.fit(t, c.window_s * (1 + 1e-6), &f)) {
      sum2 += f.velocity.squaredNorm();
      count += 3;
    }
  }
  const double measured = std::sqrt(sum2 / count);
  EXPECT_NEAR(measured, MotionGatedPredictor::speedNoise(c), 0.1 * measured);
}

TEST(MotionGatedPredictor, NoiseAloneKeepsTheRestExpert) {
  auto gate = zeroOrCv(noiseOnlyConfig(5.0));
  ZeroVelocityPredictor zero;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, kSigma);
  Eigen::Vector3d out[5], ref[5];
  int moving = 0;
  for (int i = 0; i < 60 * 15; ++i) {  // 60 s at 15 Hz
    const double t = i * kStep;
    const Eigen::Vector3d p(0.3 + n(rng), 0.1 + n(rng), 0.8 + n(rng));
    gate.observe(t, p, true);
    zero.observe(t, p, true);
    moving += gate.moving();
    if (i > 5) {
      ASSERT_TRUE(gate.predict(0.1, 5, out));
      ASSERT_TRUE(zero.predict(0.1, 5, ref));
      ASSERT_EQ(out[4], ref[4]) << "t " << t;
    }
  }
  EXPECT_EQ(moving, 0);
  // The same noise read as three times smaller (k = 5 / 3) trips the gate: the test can fail.
  auto tight = zeroOrCv(noiseOnlyConfig(5.0 / 3.0));
  moving = 0;
  for (int i = 0; i < 60 * 15; ++i) {
    tight.observe(i * kStep, Eigen::Vector3d(0.3 + n(rng), 0.1 + n(rng), 0.8 + n(rng)), true);
    moving += tight.moving();
  }
  EXPECT_GT(moving, 10);
}

TEST(MotionGatedPredictor, ASteadyReachSwitchesWithinATenthOfASecondAndRestReturns) {
  MotionGateConfig c = noiseOnlyConfig(5.0);
  c.min_speed_mps = 0.05;
  c.hold_s = 0.2;
  auto gate = zeroOrCv(c);
  ConstantVelocityPredictor cv;
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, kSigma);
  // At rest for 2 s, a 0.5 m/s reach along x for 1 s, at rest again for 2 s.
  auto x = [](double t) { return 0.3 + 0.5 * std::clamp(t - 2.0, 0.0, 1.0); };
  double switched = -1.0, rested = -1.0;
  Eigen::Vector3d out[5], ref[5];
  test::ScopedAllocationCounter counter;
  for (int i = 0; i < 5 * 15; ++i) {
    const double t = i * kStep;
    const Eigen::Vector3d p(x(t) + n(rng), 0.1 + n(rng), 0.8 + n(rng));
    gate.observe(t, p, true);
    cv.observe(t, p, true);
    if (t < 2.0) {
      ASSERT_FALSE(gate.moving()) << t;
    }
    if (switched < 0 && gate.moving()) switched = t;
    if (switched > 0 && rested < 0 && t > 3.0 && !gate.moving()) rested = t;
    if (gate.moving() && i > 5) {
      ASSERT_TRUE(gate.predict(0.1, 5, out));
      ASSERT_TRUE(cv.predict(0.1, 5, ref));
      ASSERT_EQ(out[4], ref[4]);  // the moving expert forecasts
    }
  }
  EXPECT_EQ(counter.count().allocations, 0u);
  ASSERT_GT(switched, 0.0);
  EXPECT_LE(switched - 2.0, 0.1 + 1e-9);
  ASSERT_GT(rested, 0.0);
  EXPECT_LE(rested - 3.0, 0.2 + 0.2 + kStep + 1e-9);  // the window drains, then the hold
  EXPECT_GE(rested - 3.0, 0.2 - 1e-9);                // not before the hold
}

TEST(MotionGatedPredictor, AGapReadsAsRest) {
  auto gate = zeroOrCv(noiseOnlyConfig(5.0));
  for (int i = 0; i < 30; ++i) gate.observe(i * kStep, Eigen::Vector3d(0.3 + i * 0.05, 0, 0), true);
  ASSERT_TRUE(gate.moving());
  gate.observe(30 * kStep + 1.0, Eigen::Vector3d(1.9, 0, 0), true);  // after a 1 s gap
  EXPECT_FALSE(gate.moving());
  gate.reset();
  EXPECT_FALSE(gate.moving());
}

TEST(MotionGatedPredictor, ASpeedNoHandReachesDoesNotSwitch) {
  MotionGateConfig c = noiseOnlyConfig(5.0);
  c.max_speed_mps = 3.0;
  auto gate = zeroOrCv(c);
  // At rest, then three frames 0.45 m deeper (a depth jump: 6.75 m/s), then back.
  for (int i = 0; i < 40; ++i) {
    const double x = i >= 20 && i < 23 ? 0.75 : 0.3;
    gate.observe(i * kStep, Eigen::Vector3d(x, 0.1, 0.8), true);
    ASSERT_FALSE(gate.moving()) << i << " speed " << gate.speed();
  }
  // Without the cap the same input switches: the test can fail.
  auto uncapped = zeroOrCv(noiseOnlyConfig(5.0));
  int moving = 0;
  for (int i = 0; i < 40; ++i) {
    uncapped.observe(i * kStep, Eigen::Vector3d(i >= 20 && i < 23 ? 0.75 : 0.3, 0.1, 0.8), true);
    moving += uncapped.moving();
  }
  EXPECT_GT(moving, 0);
}

TEST(PredictorFactory, BuildsGatesAndNamesWhatIsWrong) {
  std::string err;
  auto p = makePredictor("gate:zero/imm:k=3:v=0.1:w=0.3:off=0.5:hold=0.4", nullptr, &err);
  ASSERT_NE(p, nullptr) << err;
  auto* g = static_cast<MotionGatedPredictor*>(p.get());
  EXPECT_STREQ(g->rest().name(), "zero");
  EXPECT_STREQ(g->movingExpert().name(), "imm");
  EXPECT_GE(g->threshold(), 0.1);
  auto d = makePredictor("gate", nullptr, &err);
  ASSERT_NE(d, nullptr) << err;
  EXPECT_STREQ(static_cast<MotionGatedPredictor*>(d.get())->movingExpert().name(), "kcv");
  // The source's noise sets the threshold: 10 x human-assembly's noise, 10 x the threshold.
  PredictorOptions noisy;
  noisy.noise.sigma_m = 10 * kReferenceSigmaM;
  noisy.noise.median_step_s = kReferenceStepS;
  auto a = makePredictor("gate:zero/kcv:k=4:v=0", nullptr, &err);
  auto b = makePredictor("gate:zero/kcv:k=4:v=0", nullptr, &err, noisy);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(static_cast<MotionGatedPredictor*>(b.get())->threshold(),
              10 * static_cast<MotionGatedPredictor*>(a.get())->threshold(), 1e-12);
  // An expert with parameters of its own goes in brackets.
  auto nested = makePredictor("gate:zero/[select:zero/kcv:tau=4:beta=5]:k=30:v=0", nullptr, &err);
  ASSERT_NE(nested, nullptr) << err;
  EXPECT_STREQ(static_cast<MotionGatedPredictor*>(nested.get())->movingExpert().name(),
               "select:zero/kcv:tau=4:beta=5");
  auto covered = makePredictor("gate:zero/kcv:k=4^cv", nullptr, &err);
  ASSERT_NE(covered, nullptr) << err;
  EXPECT_STREQ(covered->name(), "gate:zero/kcv:k=4^cv");
  const struct {
    const char* name;
    const char* why;
  } bad[] = {{"gate:zero", "two experts REST/MOVING expected"},
             {"gate:zero/kcv/imm", "two experts REST/MOVING expected"},
             {"gate:zero/bogus", "unknown predictor 'bogus'"},
             {"gate:zero/gate", "expert 'gate'"},
             {"gate:zero/kcv:k=-1", "k must be in"},
             {"gate:zero/kcv:k=0:v=0", "k or v must be > 0"},
             {"gate:zero/kcv:w=0", "w must be in"},
             {"gate:zero/kcv:off=0", "off must be in"},
             {"gate:zero/kcv:hold=nan", "is not key=<number>"},
             {"gate:zero/kcv:tau=1", "unknown parameter 'tau'"},
             {"gate:zero/kcv:vmax=-1", "vmax must be in"},
             {"gate:zero/kcv:zero/cv", "one expert pair expected"},
             {"gate:zero/[select:zero/kcv:tau=-1]", "memory must be in"},
             {"gate:zero/lstm", "needs a weights file"}};
  for (const auto& b2 : bad) {
    err.clear();
    EXPECT_EQ(makePredictor(b2.name, nullptr, &err), nullptr) << b2.name;
    EXPECT_NE(err.find(b2.why), std::string::npos) << b2.name << ": " << err;
  }
}

}  // namespace
}  // namespace hri::prediction
