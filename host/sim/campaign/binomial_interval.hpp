#pragma once
// Confidence statements about a failure probability from k failures in n independent runs:
// the exact (Clopper-Pearson) interval, and how many runs a chosen bound needs.
namespace hri::campaign {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double regularizedIncompleteBeta(double a, double b, double x);
// The x with I_x(a, b) = p (bisection: I_x is increasing in x), p in [0, 1].
double inverseRegularizedIncompleteBeta(double a, double b, double p);

// Two-sided Clopper-Pearson interval with coverage `confidence` (0.95: each tail 2.5 %). For
// k = 0 the upper end is exactly 1 - ((1 - confidence) / 2)^(1/n); for k = n the lower end is
// ((1 - confidence) / 2)^(1/n). Requires 0 <= k <= n, n >= 1.
Interval clopperPearson(long k, long n, double confidence = 0.95);
// One-sided Clopper-Pearson upper bound (all of 1 - confidence in the upper tail). For k = 0 it
// is 1 - (1 - confidence)^(1/n), about 3/n at 95 % (the "rule of three").
double clopperPearsonUpper(long k, long n, double confidence = 0.95);
// Fewest runs that, all without failure, give a one-sided upper bound <= bound:
// ceil(ln(1 - confidence) / ln(1 - bound)), bound in (0, 1).
long runsForZeroFailureBound(double bound, double confidence = 0.95);

}  // namespace hri::campaign
