// Clopper-Pearson intervals against published values (R binom.test, scipy.stats), the closed
// forms for 0 failures, and the runs needed for a bound.
#include "sim/campaign/binomial_interval.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hri::campaign {
namespace {

TEST(ClopperPearson, MatchesRBinomTest) {
  struct Case {
    long k, n;
    double lo, hi;  // R: binom.test(k, n)$conf.int (two-sided 95 %)
  };
  for (const Case& c : {Case{0, 10, 0.0, 0.3084971}, Case{1, 10, 0.002528579, 0.4450161},
                        Case{5, 10, 0.187086, 0.812914}, Case{10, 10, 0.6915029, 1.0}}) {
    const Interval ci = clopperPearson(c.k, c.n, 0.95);
    EXPECT_NEAR(ci.lo, c.lo, 1e-6) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.hi, c.hi, 1e-6) << c.k << "/" << c.n;
  }
}

TEST(ClopperPearson, ZeroFailuresHaveTheExactUpperBound) {
  for (long n : {1L, 7L, 200L, 4000L, 1000000L}) {
    const Interval ci = clopperPearson(0, n, 0.95);
    EXPECT_EQ(ci.lo, 0.0);
    EXPECT_DOUBLE_EQ(ci.hi, 1.0 - std::pow(0.025, 1.0 / n)) << n;
    EXPECT_DOUBLE_EQ(clopperPearsonUpper(0, n, 0.95), 1.0 - std::pow(0.05, 1.0 / n)) << n;
  }
  // The rule of three: about 3/n for large n.
  EXPECT_NEAR(clopperPearsonUpper(0, 4000, 0.95) * 4000, 3.0, 0.01);
  // The beta inversion agrees with the closed form where both apply.
  EXPECT_NEAR(inverseRegularizedIncompleteBeta(1.0, 4000.0, 0.975),
              clopperPearson(0, 4000, 0.95).hi, 1e-12);
}

TEST(ClopperPearson, IntervalTailsHoldTheirProbability) {
  // The defining property: P(X >= k | lo) = 2.5 % and P(X <= k | hi) = 2.5 %; with
  // P(X <= k | p) = 1 - I_p(k + 1, n - k).
  for (const auto& [k, n] : {std::pair<long, long>{3, 50}, {17, 400}, {2, 100000}}) {
    const Interval ci = clopperPearson(k, n, 0.95);
    EXPECT_LT(ci.lo, double(k) / n);
    EXPECT_GT(ci.hi, double(k) / n);
    EXPECT_NEAR(regularizedIncompleteBeta(double(k), double(n - k + 1), ci.lo), 0.025, 1e-9);
    EXPECT_NEAR(1.0 - regularizedIncompleteBeta(double(k + 1), double(n - k), ci.hi), 0.025, 1e-9);
  }
}

TEST(RegularizedIncompleteBeta, KnownValues) {
  EXPECT_NEAR(regularizedIncompleteBeta(1, 1, 0.3), 0.3, 1e-14);      // uniform
  EXPECT_NEAR(regularizedIncompleteBeta(2, 3, 0.4), 0.5248, 1e-12);   // polynomial
  EXPECT_NEAR(regularizedIncompleteBeta(0.5, 0.5, 0.5), 0.5, 1e-12);  // symmetric
  EXPECT_NEAR(regularizedIncompleteBeta(5, 1, 0.8), std::pow(0.8, 5), 1e-14);
  EXPECT_EQ(regularizedIncompleteBeta(3, 4, 0.0), 0.0);
  EXPECT_EQ(regularizedIncompleteBeta(3, 4, 1.0), 1.0);
}

TEST(RunsForBound, ZeroFailureRunCounts) {
  // ceil(ln 0.05 / ln(1 - b)): 1e-5 -> 299572 runs (one-sided 95 %), 1e-3 -> 2995.
  EXPECT_EQ(runsForZeroFailureBound(1e-5, 0.95), 299572);
  EXPECT_EQ(runsForZeroFailureBound(1e-3, 0.95), 2995);
  // Two-sided 95 % interval's upper end = one-sided 97.5 %: ln 0.025 / ln(1 - b).
  EXPECT_EQ(runsForZeroFailureBound(1e-5, 0.975), 368887);
  for (double b : {1e-2, 1e-4, 1e-6}) {
    const long n = runsForZeroFailureBound(b, 0.95);
    EXPECT_LE(clopperPearsonUpper(0, n, 0.95), b);
    EXPECT_GT(clopperPearsonUpper(0, n - 1, 0.95), b);
  }
}

}  // namespace
}  // namespace hri::campaign
