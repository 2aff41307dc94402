#include "prediction/expert_selection_predictor.hpp"

#include <gtest/gtest.h>

#include <random>

#include "prediction/baseline_predictors.hpp"
#include "prediction/covering_predictor.hpp"
#include "prediction/predictor_factory.hpp"
#include "support/allocation_counter.hpp"

namespace hri::prediction {
namespace {

bool contains(const Sphere& outer, const Sphere& inner) {
  return (inner.center - outer.center).norm() + inner.radius <= outer.radius + 1e-12;
}

TEST(AnchoredSphere, IsCentredOnTheFirstAndHoldsBoth) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5), r(0.0, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const Sphere a{Eigen::Vector3d(u(rng), u(rng), u(rng)), r(rng)};
    const Sphere b{Eigen::Vector3d(u(rng), u(rng), u(rng)), r(rng)};
    const Sphere s = anchoredSphere(a, b);
    ASSERT_EQ(s.center, a.center) << i;
    ASSERT_TRUE(contains(s, a)) << i;
    ASSERT_TRUE(contains(s, b)) << i;
    // The smallest sphere with that centre: it touches the farther of the two.
    ASSERT_NEAR(s.radius, std::max(a.radius, (b.center - a.center).norm() + b.radius), 1e-12);
    ASSERT_GE(s.radius + 1e-12, enclosingSphere(a, b).radius) << i;
  }
}

// x(t) = 0.3 + speed·t (or at rest), seen at 30 Hz, with optional Gaussian noise.
template <class P>
void feed(P& p, double t0, double t1, double speed, double noise_m, std::mt19937* rng,
          double x0 = 0.3) {
  std::normal_distribution<double> n(0.0, noise_m);
  for (double t = t0; t <= t1 + 1e-9; t += 1.0 / 30.0) {
    const Eigen::Vector3d jitter =
        noise_m > 0 ? Eigen::Vector3d(n(*rng), n(*rng), n(*rng)) : Eigen::Vector3d::Zero();
    p.observe(t, Eigen::Vector3d(x0 + speed * (t - t0), 0.1, 0.8) + jitter, true);
  }
}

TEST(CoveringPredictor, AnchoredCoverKeepsThePrimarysForecastAndHoldsBothSpheres) {
  CoveringPredictor cover(std::make_unique<ZeroVelocityPredictor>(),
                          std::make_unique<ConstantVelocityPredictor>(), CoverShape::kAnchored);
  ZeroVelocityPredictor zero;
  ConstantVelocityPredictor cv;
  EXPECT_STREQ(cover.name(), "zero^cv");
  feed(cover, 0.0, 1.5, 1.2, 0.0, nullptr);
  feed(zero, 0.0, 1.5, 1.2, 0.0, nullptr);
  feed(cv, 0.0, 1.5, 1.2, 0.0, nullptr);
  constexpr int kSteps = 10;
  Eigen::Vector3d out[kSteps], pz[kSteps], pc[kSteps];
  ASSERT_TRUE(cover.predict(0.1, kSteps, out));
  ASSERT_TRUE(zero.predict(0.1, kSteps, pz));
  ASSERT_TRUE(cv.predict(0.1, kSteps, pc));
  for (int k = 0; k < kSteps; ++k) {
    EXPECT_LT((out[k] - pz[k]).norm(), 1e-12) << k;  // the point forecast is the primary's
    const Sphere s{out[k], cover.uncertaintyRadius(k)};
    EXPECT_TRUE(contains(s, {pz[k], zero.uncertaintyRadius(k)})) << k;
    EXPECT_TRUE(contains(s, {pc[k], cv.uncertaintyRadius(k)})) << k;
  }
  const Eigen::Vector3d last(0.3 + 1.2 * 1.5, 0.1, 0.8);
  EXPECT_NEAR(cover.firstStepSpeed(last, 0.1, out), cv.firstStepSpeed(last, 0.1, pc), 1e-9);
  std::string err;
  auto p = makePredictor("zero^cv", nullptr, &err);
  ASSERT_NE(p, nullptr) << err;
  EXPECT_STREQ(p->name(), "zero^cv");
  EXPECT_EQ(makePredictor("zero^cv+ca", nullptr, &err), nullptr);
}

std::unique_ptr<ExpertSelectionPredictor> zeroOrCv(double beta = 0.0) {
  std::vector<std::unique_ptr<HandPredictor>> experts;
  experts.push_back(std::make_unique<ZeroVelocityPredictor>());
  experts.push_back(std::make_unique<ConstantVelocityPredictor>());
  ExpertSelectionConfig c;
  c.memory_s = 1.0;
  c.softmax_beta = beta;
  return std::make_unique<ExpertSelectionPredictor>("select:zero/cv", std::move(experts), c);
}

TEST(ExpertSelectionPredictor, FollowsTheExpertWhoseRecentForecastsWereBest) {
  auto sel = zeroOrCv();
  ConstantVelocityPredictor cv;
  ZeroVelocityPredictor zero;
  std::mt19937 rng(3);
  // A steady 0.4 m/s reach: constant velocity forecasts it, holding still does not.
  feed(*sel, 0.0, 4.0, 0.4, 0.001, &rng);
  rng.seed(3);
  feed(cv, 0.0, 4.0, 0.4, 0.001, &rng);
  Eigen::Vector3d out[5], ref[5];
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  ASSERT_TRUE(cv.predict(0.1, 5, ref));
  EXPECT_EQ(sel->chosen(), 1);
  EXPECT_TRUE(sel->scored(0) && sel->scored(1));
  EXPECT_GT(sel->score(0), 3.0 * sel->score(1));
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT((out[k] - ref[k]).norm(), 1e-12) << k;
    EXPECT_EQ(sel->uncertaintyRadius(k), cv.uncertaintyRadius(k)) << k;
  }
  // Then the hand rests with 4 mm of sensor noise for 6 s: the noisy velocity makes constant
  // velocity wander, holding still wins, and the selector follows within its memory.
  feed(*sel, 4.0 + 1.0 / 30.0, 10.0, 0.0, 0.004, &rng, 0.3 + 0.4 * 4.0);
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  EXPECT_EQ(sel->chosen(), 0);
  EXPECT_LT(sel->score(0), sel->score(1));
}

TEST(ExpertSelectionPredictor, UsesTheFirstExpertUntilScoredAndAllocatesNothing) {
  auto sel = zeroOrCv();
  Eigen::Vector3d out[10];
  EXPECT_FALSE(sel->predict(0.1, 5, out));  // no history at all
  std::mt19937 rng(5);
  feed(*sel, 0.0, 0.3, 0.4, 0.0, &rng);
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  EXPECT_FALSE(sel->scored(0));
  EXPECT_EQ(sel->chosen(), 0);
  feed(*sel, 0.3 + 1.0 / 30.0, 2.0, 0.4, 0.002, &rng, 0.3 + 0.4 * 0.3);
  std::normal_distribution<double> n(0.0, 0.002);
  test::ScopedAllocationCounter counter;
  for (int i = 0; i < 90; ++i) {  // 3 s more: issuing, scoring and predicting
    const double t = 2.0 + (i + 1) / 30.0;
    sel->observe(t, Eigen::Vector3d(0.3 + 0.4 * t + n(rng), 0.1, 0.8), i % 17 != 0);
    ASSERT_TRUE(sel->predict(0.1, 10, out));
  }
  EXPECT_EQ(counter.count().allocations, 0u);
}

TEST(ExpertSelectionPredictor, AMixHoldsEveryWeightedExpertsSphere) {
  auto sel = zeroOrCv(1.0);  // a soft mix: both experts keep weight
  ZeroVelocityPredictor zero;
  ConstantVelocityPredictor cv;
  std::mt19937 rng(9), rng2(9), rng3(9);
  feed(*sel, 0.0, 4.0, 0.05, 0.003, &rng);
  feed(zero, 0.0, 4.0, 0.05, 0.003, &rng2);
  feed(cv, 0.0, 4.0, 0.05, 0.003, &rng3);
  Eigen::Vector3d out[5], pz[5], pc[5];
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  ASSERT_TRUE(zero.predict(0.1, 5, pz));
  ASSERT_TRUE(cv.predict(0.1, 5, pc));
  EXPECT_EQ(sel->chosen(), -1);  // a mix of both
  for (int k = 0; k < 5; ++k) {
    const Sphere s{out[k], sel->uncertaintyRadius(k)};
    EXPECT_TRUE(contains(s, {pz[k], zero.uncertaintyRadius(k)})) << k;
    EXPECT_TRUE(contains(s, {pc[k], cv.uncertaintyRadius(k)})) << k;
    // Strictly between the two (neither weight is 0 or 1).
    EXPECT_LT((out[k] - pz[k]).norm(), (pc[k] - pz[k]).norm() + 1e-12) << k;
  }
}

// Holds the last position, off by its own random 5 mm per forecast: two of these are equally good
// on average and their recent errors differ only by noise, the case where a selection without
// hysteresis keeps switching.
class JitteredZero final : public HandPredictor {
 public:
  explicit JitteredZero(std::uint32_t seed) : rng_(seed) {}
  const char* name() const override { return "jittered"; }
  void reset() override { have_ = false; }
  void observe(double, const Eigen::Vector3d& p, bool valid) override {
    if (valid) last_ = p, have_ = true;
  }
  bool predict(double, int steps, Eigen::Vector3d* out) override {
    if (!have_) return false;
    const Eigen::Vector3d off(n_(rng_), n_(rng_), n_(rng_));
    for (int k = 0; k < steps; ++k) out[k] = last_ + off;
    return true;
  }
  double uncertaintyRadius(int) const override { return 0.05; }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> n_{0.0, 0.005};
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  bool have_ = false;
};

std::unique_ptr<ExpertSelectionPredictor> twoJittered(const ExpertSelectionConfig& c) {
  std::vector<std::unique_ptr<HandPredictor>> experts;
  experts.push_back(std::make_unique<JitteredZero>(1));
  experts.push_back(std::make_unique<JitteredZero>(2));
  return std::make_unique<ExpertSelectionPredictor>("select:a/b", std::move(experts), c);
}

// Held-expert switches while a resting hand is seen for 30 s with 4 mm noise; the shortest time
// between two switches goes to *min_gap_s.
int switchesAtRest(ExpertSelectionPredictor& sel, std::uint32_t seed, double* min_gap_s) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.004);
  int switches = 0, held = sel.held();
  double last_switch = -1e9;
  *min_gap_s = 1e9;
  for (int i = 0; i < 900; ++i) {
    const double t = i / 30.0;
    sel.observe(t, Eigen::Vector3d(0.3 + n(rng), 0.1 + n(rng), 0.8 + n(rng)), true);
    if (sel.held() != held) {
      ++switches;
      held = sel.held();
      *min_gap_s = std::min(*min_gap_s, t - last_switch);
      last_switch = t;
    }
  }
  return switches;
}

TEST(ExpertSelectionPredictor, HysteresisHoldsThePriorWhenScoresDifferOnlyByNoise) {
  ExpertSelectionConfig plain;
  plain.memory_s = 1.0;
  double gap = 0.0;
  auto follow = twoJittered(plain);
  const int plain_switches = switchesAtRest(*follow, 21, &gap);
  // Without hysteresis the lowest score changes hands again and again.
  EXPECT_GE(plain_switches, 4);
  ExpertSelectionConfig held = plain;
  held.hold_margin = 0.5;
  held.prior = 1;
  auto sel = twoJittered(held);
  EXPECT_EQ(sel->held(), 1);  // the prior, before anything is scored
  EXPECT_EQ(switchesAtRest(*sel, 21, &gap), 0);
  EXPECT_EQ(sel->held(), 1);
  Eigen::Vector3d out[5];
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  EXPECT_EQ(sel->chosen(), 1);
  // The scores do differ: without the margin expert 1 would not always be the lower.
  EXPECT_TRUE(sel->scored(0) && sel->scored(1));
  EXPECT_LT(sel->comparedScore(1), sel->score(1));
  // A minimum dwell time spaces the switches of the plain selection.
  ExpertSelectionConfig dwell = plain;
  dwell.min_dwell_s = 2.0;
  auto slow = twoJittered(dwell);
  const int dwell_switches = switchesAtRest(*slow, 21, &gap);
  EXPECT_GE(dwell_switches, 1);
  EXPECT_LT(dwell_switches, plain_switches);
  EXPECT_GE(gap, 2.0 - 1e-9);
}

TEST(ExpertSelectionPredictor, HysteresisSwitchesOnAClearAdvantageAndFallsBackToThePrior) {
  ExpertSelectionConfig c;
  c.memory_s = 1.0;
  c.hold_margin = 0.3;
  c.prior_margin = 0.3;
  std::vector<std::unique_ptr<HandPredictor>> experts;
  experts.push_back(std::make_unique<ZeroVelocityPredictor>());
  experts.push_back(std::make_unique<ConstantVelocityPredictor>());
  auto sel = std::make_unique<ExpertSelectionPredictor>("select:zero/cv", std::move(experts), c);
  std::mt19937 rng(4);
  feed(*sel, 0.0, 3.0, 0.0, 0.003, &rng);  // at rest: zero, the prior, holds
  EXPECT_EQ(sel->held(), 0);
  // A steady 0.4 m/s reach: cv's error is a fraction of zero's, well beyond the margins.
  feed(*sel, 3.0 + 1.0 / 30.0, 7.0, 0.4, 0.001, &rng);
  EXPECT_EQ(sel->held(), 1);
  EXPECT_LT(sel->score(1), 0.3 * sel->score(0));
  Eigen::Vector3d out[5];
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  EXPECT_EQ(sel->chosen(), 1);
  // At rest again with noise: zero is better and the prior's margin brings it back.
  test::ScopedAllocationCounter counter;
  feed(*sel, 7.0 + 1.0 / 30.0, 15.0, 0.0, 0.004, &rng, 0.3 + 0.4 * 4.0);
  ASSERT_TRUE(sel->predict(0.1, 5, out));
  EXPECT_EQ(counter.count().allocations, 0u);
  EXPECT_EQ(sel->held(), 0);
  EXPECT_EQ(sel->chosen(), 0);
}

TEST(PredictorFactory, BuildsSelectionsAndNamesWhatIsWrong) {
  std::string err;
  auto p = makePredictor("select:zero/cv/kcv:tau=1.5:beta=0", nullptr, &err);
  ASSERT_NE(p, nullptr) << err;
  EXPECT_STREQ(p->name(), "select:zero/cv/kcv:tau=1.5:beta=0");
  EXPECT_EQ(static_cast<ExpertSelectionPredictor*>(p.get())->experts(), 3);
  auto hold = makePredictor("select:zero/cv/kcv:hold=0.2:prior=kcv:prior_margin=0.1:dwell=1",
                            nullptr, &err);
  ASSERT_NE(hold, nullptr) << err;
  EXPECT_EQ(static_cast<ExpertSelectionPredictor*>(hold.get())->held(), 2);  // the prior
  auto covered = makePredictor("select:zero/kcv^cv", nullptr, &err);
  ASSERT_NE(covered, nullptr) << err;
  EXPECT_STREQ(covered->name(), "select:zero/kcv^cv");
  // The default experts include the LSTM, which needs weights.
  EXPECT_EQ(makePredictor("select", nullptr, &err), nullptr);
  EXPECT_NE(err.find("needs a weights file"), std::string::npos) << err;
  const struct {
    const char* name;
    const char* why;
  } bad[] = {{"select:zero/bogus", "unknown predictor 'bogus'"},
             {"select:zero//cv", "expert ''"},
             {"select:zero/select", "expert 'select'"},
             {"select:zero:tau=-1", "memory must be in"},
             {"select:zero:tau=nan", "is not key=<number>"},
             {"select:zero:tau=", "is not key=<number>"},
             {"select:zero:gamma=1", "unknown parameter 'gamma'"},
             {"select:zero:cv", "one expert list expected"},
             {"select:zero/cv:prior=kcv", "prior 'kcv' is not in the expert list"},
             {"select:zero/cv:prior=zero:prior=cv", "one prior expert expected"},
             {"select:zero/cv:prior=", "one prior expert expected"},
             {"select:zero/cv:hold=1", "hold margin must be in [0, 1)"},
             {"select:zero/cv:hold=nan", "is not key=<number>"},
             {"select:zero/cv:prior_margin=-0.1", "prior margin must be in [0, 1)"},
             {"select:zero/cv:dwell=-1", "dwell must be in"},
             {"select:zero/cv/kcv/imm/ca/zero/cv", "needs 1 to 6 experts"}};
  for (const auto& b : bad) {
    err.clear();
    EXPECT_EQ(makePredictor(b.name, nullptr, &err), nullptr) << b.name;
    EXPECT_NE(err.find(b.why), std::string::npos) << b.name << ": " << err;
  }
}

}  // namespace
}  // namespace hri::prediction
