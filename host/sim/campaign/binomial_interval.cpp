#include "sim/campaign/binomial_interval.hpp"

#include <algorithm>
#include <cmath>

namespace hri::campaign {

namespace {
// Continued fraction of I_x(a, b) (modified Lentz), converges fast for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return h;
}
}  // namespace

double regularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::exp(log_front) * betaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - std::exp(log_front) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double inverseRegularizedIncompleteBeta(double a, double b, double p) {
  if (p <= 0.0) return 0.0;
  if (p >= 1.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // no double left between them
    (regularizedIncompleteBeta(a, b, mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Interval clopperPearson(long k, long n, double confidence) {
  const double tail = 0.5 * (1.0 - confidence);
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  Interval ci;
  if (k == 0) {
    ci.lo = 0.0;
    ci.hi = 1.0 - std::pow(tail, 1.0 / nd);
  } else if (k == n) {
    ci.lo = std::pow(tail, 1.0 / nd);
    ci.hi = 1.0;
  } else {
    ci.lo = inverseRegularizedIncompleteBeta(kd, nd - kd + 1.0, tail);
    ci.hi = inverseRegularizedIncompleteBeta(kd + 1.0, nd - kd, 1.0 - tail);
  }
  return ci;
}

double clopperPearsonUpper(long k, long n, double confidence) {
  const double alpha = 1.0 - confidence;
  if (k >= n) return 1.0;
  if (k == 0) return 1.0 - std::pow(alpha, 1.0 / static_cast<double>(n));
  return inverseRegularizedIncompleteBeta(static_cast<double>(k) + 1.0, static_cast<double>(n - k),
                                          confidence);
}

long runsForZeroFailureBound(double bound, double confidence) {
  const double n = std::log(1.0 - confidence) / std::log1p(-bound);
  long runs = static_cast<long>(std::ceil(n));
  // ceil of a rounded quotient can land one off: settle it on the bound itself.
  while (runs > 1 && clopperPearsonUpper(0, runs - 1, confidence) <= bound) --runs;
  while (clopperPearsonUpper(0, runs, confidence) > bound) ++runs;
  return std::max(1L, runs);
}

}  // namespace hri::campaign
