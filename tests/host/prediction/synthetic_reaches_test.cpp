#include "prediction/training/synthetic_reaches.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hri::prediction::training {
namespace {

SyntheticReachConfig small(std::uint64_t seed) {
  SyntheticReachConfig c;
  c.trajectories = 6;
  c.duration_s = 10.0;
  c.seed = seed;
  return c;
}

TEST(SyntheticReaches, SameSeedSameDataOtherSeedOtherData) {
  const auto a = makeSyntheticReaches(small(5));
  const auto b = makeSyntheticReaches(small(5));
  const auto c = makeSyntheticReaches(small(6));
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].p.size(), b[i].p.size());
    for (std::size_t k = 0; k < a[i].p.size(); ++k) EXPECT_EQ(a[i].p[k], b[i].p[k]);
  }
  EXPECT_NE(a[0].p[10], c[0].p[10]);
}

TEST(SyntheticReaches, NoiseFreeReachesStayInTheBoxAtHumanSpeeds) {
  SyntheticReachConfig cfg = small(9);
  cfg.trajectories = 20;
  cfg.noise_sigma_m = 0.0;
  cfg.jump_probability = 0.0;
  double fastest = 0.0;
  for (const HandTrajectory& t : makeSyntheticReaches(cfg)) {
    ASSERT_GT(t.t.size(), 100u);
    EXPECT_TRUE(t.t[1] - t.t[0] == 1.0 / 15.0 || t.t[1] - t.t[0] == 1.0 / 30.0);
    EXPECT_NEAR(t.t.back(), cfg.duration_s, 0.07);
    for (std::size_t k = 0; k < t.p.size(); ++k) {
      EXPECT_TRUE((t.p[k].array().abs() <= 0.5 * cfg.box_m + 1e-9).all()) << t.name << " " << k;
      EXPECT_EQ(t.valid[k], 1);
      if (k > 0) {
        const double v = (t.p[k] - t.p[k - 1]).norm() / (t.t[k] - t.t[k - 1]);
        EXPECT_LE(v, cfg.max_peak_speed + 1e-6);  // a chord is never faster than the peak
        fastest = std::max(fastest, v);
      }
    }
  }
  EXPECT_GT(fastest, 1.5);  // the fast end of the range is present
}

TEST(SyntheticReaches, NoiseHasTheConfiguredLevelAndJumps) {
  SyntheticReachConfig clean = small(3), noisy = small(3);
  clean.noise_sigma_m = 0.0;
  clean.jump_probability = 0.0;
  const auto a = makeSyntheticReaches(clean);
  const auto b = makeSyntheticReaches(noisy);
  // Same seed, same paths (the noise has its own random stream).
  double ss = 0.0;
  int n = 0, jumps = 0;
  for (std::size_t k = 0; k < a[0].p.size(); ++k) {
    const double e = (b[0].p[k] - a[0].p[k]).norm();
    if (e > 0.02) {
      ++jumps;
    } else {
      ss += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(std::sqrt(ss / n / 3.0), noisy.noise_sigma_m, 0.3 * noisy.noise_sigma_m);
  EXPECT_GT(jumps, 0);
  EXPECT_LT(jumps, static_cast<int>(0.06 * a[0].p.size()));
}

}  // namespace
}  // namespace hri::prediction::training
