#include "planning/qp/active_set_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#ifdef __FMA__
#include <immintrin.h>
#endif

namespace hri::qp {

namespace {

bool isFiniteBound(double b) {
  return std::abs(b) < kInfinity;
}

// A two-sided constraint is an equality when its bounds coincide.
bool boundsEqual(double lo, double hi) {
  return isFiniteBound(lo) && isFiniteBound(hi) && hi - lo <= 1e-14 * std::max(1.0, std::abs(lo));
}

using RowMap = Eigen::Map<const RowMatrixXd>;
using VecMap = Eigen::Map<const Eigen::VectorXd>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// aᵀb, and aᵀb with aᵀa in one pass over a. The scans call these once per row: Eigen's
// reduction keeps one or two accumulators (latency-bound, about 3× slower than a product over many
// rows at n = 140); four independent 4-wide accumulators hide the FMA latency. Tiny sizes (the
// plane QP: n = 5) as plain loops. Vec4 is a GCC/Clang vector extension: 4 doubles (AVX2 with
// x86-64-v3, two SSE/NEON registers elsewhere), kept inside these functions: passing it by value
// would change the ABI between -march settings (-Wpsabi).
typedef double Vec4 __attribute__((vector_size(32)));

inline double dotN(const double* a, const double* b, int n) {
  if (n < 16) {
    double s = 0.0;
    for (int j = 0; j < n; ++j) s += a[j] * b[j];
    return s;
  }
  Vec4 s0 = {}, s1 = {}, s2 = {}, s3 = {};
  Vec4 a0, a1, a2, a3, b0, b1, b2, b3;
  int j = 0;
  for (; j + 16 <= n; j += 16) {
    std::memcpy(&a0, a + j, sizeof a0);
    std::memcpy(&a1, a + j + 4, sizeof a1);
    std::memcpy(&a2, a + j + 8, sizeof a2);
    std::memcpy(&a3, a + j + 12, sizeof a3);
    std::memcpy(&b0, b + j, sizeof b0);
    std::memcpy(&b1, b + j + 4, sizeof b1);
    std::memcpy(&b2, b + j + 8, sizeof b2);
    std::memcpy(&b3, b + j + 12, sizeof b3);
    s0 += a0 * b0;
    s1 += a1 * b1;
    s2 += a2 * b2;
    s3 += a3 * b3;
  }
  for (; j + 4 <= n; j += 4) {
    std::memcpy(&a0, a + j, sizeof a0);
    std::memcpy(&b0, b + j, sizeof b0);
    s0 += a0 * b0;
  }
  const Vec4 t = (s0 + s1) + (s2 + s3);
  double s = (t[0] + t[1]) + (t[2] + t[3]);
  for (; j < n; ++j) s += a[j] * b[j];
  return s;
}

// Returns aᵀb and stores aᵀa.
inline double dotAndNorm2(const double* a, const double* b, int n, double& aa) {
  if (n < 16) {
    double s = 0.0, q = 0.0;
    for (int j = 0; j < n; ++j) {
      s += a[j] * b[j];
      q += a[j] * a[j];
    }
    aa = q;
    return s;
  }
  Vec4 s0 = {}, s1 = {}, q0 = {}, q1 = {};
  Vec4 a0, a1, b0, b1;
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    std::memcpy(&a0, a + j, sizeof a0);
    std::memcpy(&a1, a + j + 4, sizeof a1);
    std::memcpy(&b0, b + j, sizeof b0);
    std::memcpy(&b1, b + j + 4, sizeof b1);
    s0 += a0 * b0;
    s1 += a1 * b1;
    q0 += a0 * a0;
    q1 += a1 * a1;
  }
  for (; j + 4 <= n; j += 4) {
    std::memcpy(&a0, a + j, sizeof a0);
    std::memcpy(&b0, b + j, sizeof b0);
    s0 += a0 * b0;
    q0 += a0 * a0;
  }
  const Vec4 ts = s0 + s1;
  const Vec4 tq = q0 + q1;
  double s = (ts[0] + ts[1]) + (ts[2] + ts[3]);
  double q = (tq[0] + tq[1]) + (tq[2] + tq[3]);
  for (; j < n; ++j) {
    s += a[j] * b[j];
    q += a[j] * a[j];
  }
  aa = q;
  return s;
}

// Tiny sizes (n ≤ 8, the plane QP): plain loops on the column-major workspace (leading dimension
// ld). Eigen's dynamic-size kernels cost more in call and blocking overhead than the arithmetic.
// b ← R⁻¹b, R upper triangular q × q
inline void tinyUpperSolve(const double* R, int ld, int q, double* b) {
  for (int k = q - 1; k >= 0; --k) {
    double s = b[k];
    for (int j = k + 1; j < q; ++j) s -= R[j * ld + k] * b[j];
    b[k] = s / R[k * ld + k];
  }
}

// Vector compare results: lanes of all ones (true) or zeros, as 64-bit integers.
typedef long long Mask4 __attribute__((vector_size(32)));

// Vec4 by reference only (see Vec4 above).
inline void load4(Vec4& v, const double* p) {
  std::memcpy(&v, p, sizeof v);
}
inline void store4(double* p, const Vec4& v) {
  std::memcpy(p, &v, sizeof v);
}

// acc + a·b rounded as the compiler rounds `acc += a * b` in a loop on this target: one fused
// operation where the target has FMA (x86-64-v3), two roundings elsewhere. Written out where a
// sum of products is unrolled: in a₀x₀ + a₁x₁ the compiler may fuse either product, and the tiny
// scan must round as the axpy loops it replaces (one product at a time, in column order).
inline double mulAdd(double a, double b, double acc) {
#ifdef __FMA__
  return std::fma(a, b, acc);
#else
  return acc + a * b;
#endif
}
inline void mulAdd4(Vec4& acc, const Vec4& a, const Vec4& b) {
#ifdef __FMA__
  acc = reinterpret_cast<Vec4>(_mm256_fmadd_pd(
      reinterpret_cast<__m256d>(a), reinterpret_cast<__m256d>(b), reinterpret_cast<__m256d>(acc)));
#else
  acc = acc + a * b;
#endif
}

// Largest entry of v[0..m) above `floor` (NaN never is), else floor; `first` = the first index
// holding it (-1 if none): what a loop `if (v[i] > best) best = v[i], first = i` finds.
inline double firstMaxAbove(const double* v, int m, double floor, int& first) {
  first = -1;
  double top = floor;
  for (int i = 0; i < m; ++i) {
    if (v[i] > top) {
      top = v[i];
      first = i;
    }
  }
  return top;
}

// The tiny scan (plane QP): scaled row values value = Ãx from the column-major copy acol (m rows,
// N columns) and violation scores (score = violation when beyond the tolerance, else 0), four rows
// at a time with the values in registers. Per row the same operations as one axpy per column
// (a₀x₀, then + aⱼxⱼ in column order) and the same score formula as before, so the same bits.
// Returns the largest score (0 if none is positive) and in `first` the first row holding it.
template <int N>
double tinyScanRows(const double* acol, int m, const double* x, const double* lo_s,
                    const double* hi_s, const double* lo_t, const double* hi_t, double* value,
                    double* score, int& first) {
  Vec4 xb[N];
  for (int j = 0; j < N; ++j) xb[j] = Vec4{x[j], x[j], x[j], x[j]};
  const Vec4 zero = {};
  const Vec4 four = {4.0, 4.0, 4.0, 4.0};
  Vec4 mx = zero;
  Vec4 at = {-1.0, -1.0, -1.0, -1.0};  // per lane: first row of its largest score
  Vec4 row = {0.0, 1.0, 2.0, 3.0};
  int i = 0;
  for (; i + 4 <= m; i += 4) {
    Vec4 a, val, lo, hi, lt, ht;
    load4(a, acol + i);
    val = a * xb[0];
    for (int j = 1; j < N; ++j) {
      load4(a, acol + j * m + i);
      mulAdd4(val, a, xb[j]);
    }
    store4(value + i, val);
    load4(lo, lo_s + i);
    load4(hi, hi_s + i);
    load4(lt, lo_t + i);
    load4(ht, hi_t + i);
    const Vec4 lv = lo - val;
    const Vec4 hv = val - hi;
    const Vec4 v = lv > hv ? lv : hv;
    const Mask4 violated = (val < lt) | (val > ht);
    const Vec4 sc = violated ? v : zero;
    store4(score + i, sc);
    const Mask4 better = sc > mx;
    mx = better ? sc : mx;
    at = better ? row : at;
    row += four;
  }
  double top = 0.0;
  first = -1;
  for (int k = 0; k < 4; ++k) {
    if (mx[k] > top || (mx[k] == top && top > 0.0 && at[k] < first)) {
      top = mx[k];
      first = static_cast<int>(at[k]);
    }
  }
  for (; i < m; ++i) {  // later rows: only a strictly larger score moves `first`
    double val = acol[i] * x[0];
    for (int j = 1; j < N; ++j) val = mulAdd(acol[j * m + i], x[j], val);
    value[i] = val;
    const double lv = lo_s[i] - val;
    const double hv = val - hi_s[i];
    const double v = lv > hv ? lv : hv;
    const bool violated = (val < lo_t[i]) | (val > hi_t[i]);
    score[i] = violated ? v : 0.0;
    if (score[i] > top) {
      top = score[i];
      first = i;
    }
  }
  return top;
}

// Fixed-size kernels for the tiny path: N (the number of variables) is a compile-time constant,
// so the loops over the variables unroll; the loops over the working set (q ≤ N) stay. Sums
// of products are explicit mulAdd chains in index order (the order of the loops they replace).
// Q, R, L⁻¹ are column-major with leading dimension ld.
// Σᵢ aᵢbᵢ
template <int N>
inline double fixedDot(const double* a, const double* b) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) s = mulAdd(a[i], b[i], s);
  return s;
}
// out = Qᵀw (Q: N × q)
template <int N>
inline void fixedMulT(const double* Q, int ld, int q, const double* w, double* out) {
  for (int k = 0; k < q; ++k) out[k] = fixedDot<N>(Q + k * ld, w);
}
// w += sign·Q r
template <int N>
inline void fixedMulAdd(const double* Q, int ld, int q, const double* r, double sign, double* w) {
  for (int k = 0; k < q; ++k) {
    const double* c = Q + k * ld;
    const double rk = sign * r[k];
    for (int i = 0; i < N; ++i) w[i] = mulAdd(c[i], rk, w[i]);
  }
}
// out = L a, L lower triangular N × N (column by column)
template <int N>
inline void fixedLowerMul(const double* L, int ld, const double* a, double* out) {
  for (int i = 0; i < N; ++i) out[i] = 0.0;
  for (int j = 0; j < N; ++j) {
    const double* c = L + j * ld;
    for (int i = j; i < N; ++i) out[i] = mulAdd(c[i], a[j], out[i]);
  }
}
// out = −Lᵀw, L lower triangular N × N
template <int N>
inline void fixedLowerTMulNeg(const double* L, int ld, const double* w, double* out) {
  for (int j = 0; j < N; ++j) {
    const double* c = L + j * ld;
    double s = 0.0;
    for (int i = j; i < N; ++i) s = mulAdd(c[i], w[i], s);
    out[j] = -s;
  }
}
// Classical Gram-Schmidt of m against Q (N × q) with one re-orthogonalisation when the norm drops
// below 0.7 of ‖m‖: w = m − Q r, r = Qᵀm (+ the second pass; r2 is scratch). Returns ‖w‖ and ‖m‖.
template <int N>
inline double fixedGramSchmidt(const double* Q, int ld, int q, const double* m, double* r,
                               double* w, double* r2, double& norm_m) {
  norm_m = std::sqrt(fixedDot<N>(m, m));
  fixedMulT<N>(Q, ld, q, m, r);
  for (int i = 0; i < N; ++i) w[i] = m[i];
  fixedMulAdd<N>(Q, ld, q, r, -1.0, w);
  double norm_w = std::sqrt(fixedDot<N>(w, w));
  if (norm_w < 0.7 * norm_m) {
    fixedMulT<N>(Q, ld, q, w, r2);
    fixedMulAdd<N>(Q, ld, q, r2, -1.0, w);
    for (int k = 0; k < q; ++k) r[k] += r2[k];
    norm_w = std::sqrt(fixedDot<N>(w, w));
  }
  return norm_w;
}

// Calls f(std::integral_constant<int, n>{}) for the tiny sizes n = 1..8, so that loops over the
// variables have a compile-time trip count (the plane QP: n = 5).
template <typename F>
inline void withTinySize(int n, F&& f) {
  switch (n) {
    case 1:
      f(std::integral_constant<int, 1>{});
      break;
    case 2:
      f(std::integral_constant<int, 2>{});
      break;
    case 3:
      f(std::integral_constant<int, 3>{});
      break;
    case 4:
      f(std::integral_constant<int, 4>{});
      break;
    case 5:
      f(std::integral_constant<int, 5>{});
      break;
    case 6:
      f(std::integral_constant<int, 6>{});
      break;
    case 7:
      f(std::integral_constant<int, 7>{});
      break;
    default:
      f(std::integral_constant<int, 8>{});
      break;
  }
}

}  // namespace

const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration-limit";
    case QpStatus::kNumericalFailure:
      return "numerical-failure";
    case QpStatus::kInvalidInput:
      return "invalid-input";
    case QpStatus::kNotConvex:
      return "not-convex";
  }
  return "unknown";
}

ActiveSetSolver::ActiveSetSolver(int max_variables, int max_rows, QpSettings settings)
    : settings_(settings),
      nmax_(std::max(1, max_variables)),
      mmax_(std::max(0, max_rows)),
      H_(nmax_, nmax_),
      Linv_(nmax_, nmax_),
      Q_(nmax_, nmax_),
      R_(nmax_, nmax_),
      v_(nmax_),
      x_(nmax_),
      ax_(std::max(1, mmax_)),
      row_scale_(std::max(1, mmax_)),
      y_(nmax_),
      ystar_(nmax_),
      rhs_(nmax_),
      coef_(nmax_),
      mapped_(nmax_),
      work_n_(nmax_),
      work_n2_(nmax_),
      g_prox_(nmax_),
      x_prev_(nmax_),
      Hs_(nmax_, nmax_),
      as_buf_(std::max(1, nmax_ * mmax_)),
      gs_(nmax_),
      lbs_(nmax_),
      ubs_(nmax_),
      lbAs_(std::max(1, mmax_)),
      ubAs_(std::max(1, mmax_)),
      D_(nmax_),
      E_(std::max(1, mmax_)),
      prox_mark_(nmax_ + mmax_, 0),
      lo_s_(std::max(1, mmax_)),
      hi_s_(std::max(1, mmax_)),
      blo_(nmax_),
      bhi_(nmax_),
      gap_(std::max(1, mmax_)),
      x_ref_(nmax_),
      tiny_(nmax_ <= kTinyVariables),
      acol_(tiny_ ? nmax_ * std::max(1, mmax_) : 0),
      lo_t_(tiny_ ? std::max(1, mmax_) : 0),
      hi_t_(tiny_ ? std::max(1, mmax_) : 0),
      row_copy_(nmax_, nmax_),
      raw_row_(nmax_),
      active_(nmax_),
      previous_(nmax_),
      guess_copy_(nmax_ + mmax_),
      side_of_(nmax_ + mmax_, ConstraintSide::kInactive),
      implied_(nmax_ + mmax_),
      cert_items_(nmax_ + 1),
      cert_z_(nmax_ + 1),
      dual_rb_(nmax_),
      dual_qv_(nmax_) {
  x_.setZero();
  y_.setZero();
}

bool ActiveSetSolver::choleskyInverse(const Eigen::MatrixXd& M, int n, double shift) {
  // Cholesky M + shift·I = L Lᵀ into R_ (scratch), then L⁻¹ into Linv_. Plain loops: this runs
  // once per Hessian, outside the solve, and keeps the workspace fixed.
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, std::abs(M(i, i)));
  auto L = R_.topLeftCorner(n, n);
  L.setZero();
  const double pivot_floor = 1e-14 * std::max(1.0, max_diag) * n;
  for (int j = 0; j < n; ++j) {
    double d = M(j, j) + shift;
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > pivot_floor)) return false;
    const double ljj = std::sqrt(d);
    L(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) {
      double s = M(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / ljj;
    }
  }
  auto Li = Linv_.topLeftCorner(n, n);
  Li.setZero();
  for (int j = 0; j < n; ++j) {  // column j of L⁻¹ by forward substitution
    Li(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) s -= L(i, k) * Li(k, j);
      Li(i, j) = s / L(i, i);
    }
  }
  return true;
}

QpStatus ActiveSetSolver::factorizeHessian(const double* H, int n) {
  factorized_ = false;
  if (H == nullptr || n <= 0 || n > nmax_) return QpStatus::kInvalidInput;
  double max_diag = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double h = H[i * n + j];
      if (!std::isfinite(h)) return QpStatus::kInvalidInput;
      H_(i, j) = 0.5 * (h + H[j * n + i]);  // symmetrise: tolerate round-off asymmetry
    }
    max_diag = std::max(max_diag, std::abs(H_(i, i)));
  }
  regularised_ = false;
  delta_ = 0.0;
  if (!choleskyInverse(H_, n, 0.0)) {
    // Not positive definite to working precision. Convex to the tolerance (H + τ·s·I positive
    // definite, s = max(1, max Hᵢᵢ)) is convex, as for the reference solvers: such problems take
    // the robust path (scaling and proximal iterations, solveRegularised). Otherwise indefinite.
    if (settings_.regularisation <= 0.0) return QpStatus::kNotConvex;
    const double tau = std::max(settings_.convexity_tolerance, settings_.regularisation);
    if (!choleskyInverse(H_, n, tau * std::max(1.0, max_diag))) return QpStatus::kNotConvex;
    regularised_ = true;  // Linv_ is rebuilt for the scaled problem in every solve
  }
  n_ = n;
  factorized_ = true;
  previous_count_ = 0;
  reusable_ = false;
  q_ = 0;
  return QpStatus::kOptimal;
}

bool ActiveSetSolver::validate(const QpView& p, QpResult& r) const {
  r.status = QpStatus::kInvalidInput;
  if (p.n <= 0 || p.n > nmax_ || p.m < 0 || p.m > mmax_ || p.g == nullptr) return false;
  if (p.m > 0 && (p.A == nullptr || p.lbA == nullptr || p.ubA == nullptr)) return false;
  for (int i = 0; i < p.n; ++i) {
    if (!std::isfinite(p.g[i])) {
      r.violated_constraint = i;
      return false;
    }
  }
  auto checkBounds = [&](const double* lo, const double* hi, int count, int offset) {
    if (lo == nullptr && hi == nullptr) return true;
    for (int i = 0; i < count; ++i) {
      const double l = lo ? lo[i] : -kInfinity;
      const double u = hi ? hi[i] : kInfinity;
      if (std::isnan(l) || std::isnan(u)) {
        r.violated_constraint = offset + i;
        return false;
      }
      if (l > u && !boundsEqual(u, l)) {  // empty interval: infeasible, not invalid
        r.status = QpStatus::kInfeasible;
        r.violated_constraint = offset + i;
        return false;
      }
    }
    return true;
  };
  if (!checkBounds(p.lb, p.ub, p.n, 0)) return false;
  if (!checkBounds(p.lbA, p.ubA, p.m, p.n)) return false;
  r.status = QpStatus::kOptimal;
  return true;
}

double ActiveSetSolver::bound(const QpView& p, int idx, ConstraintSide side) const {
  const int n = p.n;
  if (idx < n) {
    if (side == ConstraintSide::kUpper) return p.ub ? p.ub[idx] : kInfinity;
    return p.lb ? p.lb[idx] : -kInfinity;
  }
  if (side == ConstraintSide::kUpper) return p.ubA[idx - n];
  return p.lbA[idx - n];
}

void ActiveSetSolver::mapNormal(const QpView& p, int idx) {
  const int n = p.n;
  if (idx < n) {  // simple bound: L⁻¹ eᵢ is a column of L⁻¹, no product needed
    mapped_.head(n) = Linv_.col(idx).head(n);
    raw_is_row_ = false;
    return;
  }
  const double* a = p.A + static_cast<std::ptrdiff_t>(idx - n) * n;
  raw_row_.head(n) = VecMap(a, n);
  raw_is_row_ = true;
  // L⁻¹ is lower triangular: entries of a before its first nonzero leave the head of L⁻¹a zero,
  // entries after its last nonzero drop columns. MPC rows of step k only involve u_0..u_{k-1}.
  if (tiny_) {  // mapped = L⁻¹a, column by column of L⁻¹
    const int ldl = static_cast<int>(Linv_.outerStride());
    withTinySize(n, [&](auto N) {
      fixedLowerMul<decltype(N)::value>(Linv_.data(), ldl, a, mapped_.data());
    });
    return;
  }
  int first = 0, last = n - 1;
  while (first < n && a[first] == 0.0) ++first;
  while (last > first && a[last] == 0.0) --last;
  mapped_.head(first).setZero();
  if (first == n) return;
  const int len = last - first + 1;
  mapped_.segment(first, n - first).noalias() =
      Linv_.block(first, first, n - first, len).triangularView<Eigen::Lower>() *
      VecMap(a + first, len);
}

bool ActiveSetSolver::appendActive(int idx, ConstraintSide side, double y0) {
  const int n = n_;
  const int q = q_;
  auto Qq = Q_.topLeftCorner(n, q);
  auto r = rhs_.head(q);
  auto w = work_n_.head(n);
  // Classical Gram-Schmidt with one conditional re-orthogonalisation ("twice is enough").
  double norm_w;
  double norm_m;
  if (tiny_) {
    const int ld = static_cast<int>(Q_.outerStride());
    withTinySize(n, [&](auto N) {
      norm_w = fixedGramSchmidt<decltype(N)::value>(Q_.data(), ld, q, mapped_.data(), r.data(),
                                                    w.data(), coef_.data(), norm_m);
    });
  } else {
    norm_m = std::sqrt(dotN(mapped_.data(), mapped_.data(), n));
    r.noalias() = Qq.transpose() * mapped_.head(n);
    w = mapped_.head(n);
    w.noalias() -= Qq * r;
    norm_w = w.norm();
    if (norm_w < 0.7 * norm_m) {
      auto r2 = coef_.head(q);
      r2.noalias() = Qq.transpose() * w;
      w.noalias() -= Qq * r2;
      r += r2;
      norm_w = w.norm();
    }
  }
  if (q >= n || !(norm_w > settings_.dependency_tolerance * norm_m)) {
    // Dependent: coef_ = p with L⁻¹a ≈ M_W p = Q R p.
    coef_.head(q) = r;
    if (tiny_) {
      tinyUpperSolve(R_.data(), static_cast<int>(R_.outerStride()), q, coef_.data());
    } else {
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(coef_.head(q));
    }
    return false;
  }
  Q_.col(q).head(n) = w / norm_w;
  R_.col(q).head(q) = r;
  R_(q, q) = norm_w;
  if (idx >= n) gap_[idx - n] = -kInf;  // evaluated again once it leaves the working set
  active_[q] = {idx, side};
  y_[q] = y0;
  side_of_[idx] = side;
  if (raw_is_row_) row_copy_.col(q).head(n) = raw_row_.head(n);
  ++q_;
  return true;
}

template <int N>
void ActiveSetSolver::removeActiveTiny(int k) {
  // removeActive for N ≤ 8 variables: the same shift and rotations as plain loops on the column
  // storage (Eigen's dynamic-size block copies cost more than the arithmetic here).
  const int q = q_;
  const int ldr = static_cast<int>(R_.outerStride());
  const int ldq = static_cast<int>(Q_.outerStride());
  double* R = R_.data();
  double* Q = Q_.data();
  for (int c = k; c < q - 1; ++c) {
    for (int i = 0; i < c + 2; ++i) R[c * ldr + i] = R[(c + 1) * ldr + i];
  }
  for (int c = k; c < q - 1; ++c) {
    const double a = R[c * ldr + c];
    const double b = R[c * ldr + c + 1];
    const double h = std::sqrt(a * a + b * b);  // norms of mapped normals: no overflow
    if (h == 0.0) continue;
    const double cs = a / h;
    const double sn = b / h;
    R[c * ldr + c] = h;
    R[c * ldr + c + 1] = 0.0;
    for (int j = c + 1; j < q - 1; ++j) {
      const double t1 = R[j * ldr + c];
      const double t2 = R[j * ldr + c + 1];
      R[j * ldr + c] = cs * t1 + sn * t2;
      R[j * ldr + c + 1] = -sn * t1 + cs * t2;
    }
    double* qc = Q + c * ldq;
    double* qd = qc + ldq;
    for (int i = 0; i < N; ++i) {
      const double u = qc[i];
      const double w = qd[i];
      qc[i] = cs * u + sn * w;
      qd[i] = cs * w - sn * u;
    }
  }
  const int ldc = static_cast<int>(row_copy_.outerStride());
  double* rows = row_copy_.data();
  for (int c = k; c < q - 1; ++c) {
    active_[c] = active_[c + 1];
    y_[c] = y_[c + 1];
    if (active_[c].index >= N) {
      for (int i = 0; i < N; ++i) rows[c * ldc + i] = rows[(c + 1) * ldc + i];
    }
  }
  --q_;
}

void ActiveSetSolver::removeActive(int k) {
  const int n = n_;
  const int q = q_;
  side_of_[active_[k].index] = ConstraintSide::kInactive;
  dual_valid_ = std::min(dual_valid_, k);  // entries from k on change
  if (tiny_) {
    withTinySize(n, [&](auto N) { removeActiveTiny<decltype(N)::value>(k); });
    return;
  }
  // Drop column k of R; the result is upper Hessenberg from k on. Givens rotations restore the
  // triangle and are applied to Q's columns so that Q R still equals the mapped normals.
  for (int c = k; c < q - 1; ++c) R_.col(c).head(c + 2) = R_.col(c + 1).head(c + 2);
  for (int c = k; c < q - 1; ++c) {
    const double a = R_(c, c);
    const double b = R_(c + 1, c);
    // |a|, |b| are norms of mapped normals, far from overflow: no need for std::hypot's care.
    const double h = std::sqrt(a * a + b * b);
    if (h == 0.0) continue;
    const double cs = a / h;
    const double sn = b / h;
    R_(c, c) = h;
    R_(c + 1, c) = 0.0;
    for (int j = c + 1; j < q - 1; ++j) {
      const double t1 = R_(c, j);
      const double t2 = R_(c + 1, j);
      R_(c, j) = cs * t1 + sn * t2;
      R_(c + 1, j) = -sn * t1 + cs * t2;
    }
    auto qc = Q_.col(c).head(n);
    auto qd = Q_.col(c + 1).head(n);
    work_n2_.head(n) = cs * qc + sn * qd;
    qd = cs * qd - sn * qc;
    qc = work_n2_.head(n);
  }
  for (int c = k; c < q - 1; ++c) {
    active_[c] = active_[c + 1];
    y_[c] = y_[c + 1];
    if (active_[c].index >= n) row_copy_.col(c).head(n) = row_copy_.col(c + 1).head(n);
  }
  --q_;
}

void ActiveSetSolver::refactorize(const QpView& p) {
  const int q = q_;
  for (int k = 0; k < implied_count_; ++k) side_of_[implied_[k]] = ConstraintSide::kInactive;
  implied_count_ = 0;
  for (int k = 0; k < q; ++k) {
    guess_copy_[k] = active_[k];
    ystar_[k] = y_[k];
    side_of_[active_[k].index] = ConstraintSide::kInactive;
  }
  q_ = 0;
  dual_valid_ = 0;
  for (int k = 0; k < q; ++k) {
    mapNormal(p, guess_copy_[k].index);
    appendActive(guess_copy_[k].index, guess_copy_[k].side, ystar_[k]);
  }
}

void ActiveSetSolver::computeDualCandidate(const QpView& p) {
  // R y* = -(R⁻ᵀ b_W + Qᵀ v): the multipliers that put every working constraint at equality.
  const int n = n_;
  const int q = q_;
  auto ys = ystar_.head(q);
  auto boundOf = [&](int k) {
    const ActiveConstraint& c = active_[k];
    return bound(
        p, c.index,
        c.side == ConstraintSide::kUpper ? ConstraintSide::kUpper : ConstraintSide::kLower);
  };
  if (tiny_) {
    // Entry k of R⁻ᵀb_W and of Qᵀv depends only on the first k+1 working constraints: entries
    // before dual_valid_ are kept from the last call (an addition appends one, a removal at k
    // recomputes from k), the same operations as a full forward substitution.
    const int ld = static_cast<int>(R_.outerStride());
    const int ldq = static_cast<int>(Q_.outerStride());
    double* u = dual_rb_.data();
    double* t = dual_qv_.data();
    withTinySize(n, [&](auto N) {
      for (int k = dual_valid_; k < q; ++k) {
        const double* c = R_.data() + k * ld;
        double s = boundOf(k);
        for (int j = 0; j < k; ++j) s -= c[j] * u[j];
        u[k] = s / c[k];
        t[k] = fixedDot<decltype(N)::value>(Q_.data() + k * ldq, v_.data());
      }
    });
    dual_valid_ = q;
    for (int k = 0; k < q; ++k) ys[k] = u[k] + t[k];
    tinyUpperSolve(R_.data(), ld, q, ys.data());
    ys = -ys;
    return;
  }
  for (int k = 0; k < q; ++k) ys[k] = boundOf(k);
  auto Rq = R_.topLeftCorner(q, q);
  Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(ys);
  ys.noalias() += Q_.topLeftCorner(n, q).transpose() * v_.head(n);
  Rq.triangularView<Eigen::Upper>().solveInPlace(ys);
  ys = -ys;
}

void ActiveSetSolver::computePrimal(const double* /*g*/) {
  // x = -L⁻ᵀ (v + Q R y)
  const int n = n_;
  const int q = q_;
  if (tiny_) {
    const int ldr = static_cast<int>(R_.outerStride());
    double* t = coef_.data();
    for (int k = 0; k < q; ++k) {  // t = R y
      double s = 0.0;
      for (int j = k; j < q; ++j) s += R_.data()[j * ldr + k] * y_[j];
      t[k] = s;
    }
    double* w = work_n_.data();
    for (int i = 0; i < n; ++i) w[i] = v_[i];
    const int ldq = static_cast<int>(Q_.outerStride());
    const int ldl = static_cast<int>(Linv_.outerStride());
    withTinySize(n, [&](auto N) {
      fixedMulAdd<decltype(N)::value>(Q_.data(), ldq, q, t, 1.0, w);
      fixedLowerTMulNeg<decltype(N)::value>(Linv_.data(), ldl, w, x_.data());  // x = −L⁻ᵀw
    });
    return;
  }
  auto t = coef_.head(q);
  t.noalias() = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>() * y_.head(q);
  auto w = work_n_.head(n);
  w = v_.head(n);
  w.noalias() += Q_.topLeftCorner(n, q) * t;
  x_.head(n).noalias() = Linv_.topLeftCorner(n, n).triangularView<Eigen::Lower>().transpose() * w;
  x_.head(n) = -x_.head(n);
}

bool ActiveSetSolver::rowIsZero(const QpView& p, int row) const {
  const double* a = p.A + static_cast<std::ptrdiff_t>(row) * p.n;
  for (int j = 0; j < p.n; ++j) {
    if (a[j] != 0.0) return false;
  }
  return true;
}

void ActiveSetSolver::prepareBounds(const QpView& p) {
  const double tol = settings_.primal_tolerance;
  // A bound is violated when (lo - x) > tol·max(1, |lo|), i.e. x < blo_.
  for (int i = 0; i < p.n; ++i) {
    const double lo = p.lb ? p.lb[i] : -kInfinity;
    const double hi = p.ub ? p.ub[i] : kInfinity;
    blo_[i] = lo > -kInfinity ? lo - tol * std::max(1.0, std::abs(lo)) : -kInf;
    bhi_[i] = hi < kInfinity ? hi + tol * std::max(1.0, std::abs(hi)) : kInf;
  }
}

inline bool ActiveSetSolver::prepareRow(const QpView& p, int i, double nr2) {
  if (!std::isfinite(nr2)) {
    bad_row_ = p.n + i;
    bad_row_infeasible_ = false;
    return false;
  }
  const double lo = p.lbA[i];
  const double hi = p.ubA[i];
  if (nr2 <= negligible2_) {
    // A zero or negligible row (norm ≤ negligible_row × the largest row norm) is the constant 0:
    // infeasible if its bounds exclude 0, otherwise irrelevant. Never normalised into a
    // constraint (1e-17 noise scaled to unit norm would be one).
    row_scale_[i] = 0.0;
    lo_s_[i] = -kInf;
    hi_s_[i] = kInf;
    if (tiny_) {
      lo_t_[i] = -kInf;
      hi_t_[i] = kInf;
    }
    ++degenerate_rows_;
    const double tol = settings_.primal_tolerance;
    if (lo > tol || hi < -tol) {
      bad_row_ = p.n + i;
      bad_row_infeasible_ = true;
      // The row alone is the certificate: z = ∓1 on its violated side, Aᵀz = ∓a ≈ 0.
      cert_items_[0] = {p.n + i, lo > tol ? ConstraintSide::kLower : ConstraintSide::kUpper};
      cert_z_[0] = lo > tol ? -1.0 : 1.0;
      cert_count_ = 1;
      return false;
    }
    return true;
  }
  const double scale = 1.0 / std::sqrt(nr2);
  row_scale_[i] = scale;
  lo_s_[i] = lo > -kInfinity ? lo * scale : -kInf;
  hi_s_[i] = hi < kInfinity ? hi * scale : kInf;
  if (tiny_) {
    const double tol = settings_.primal_tolerance;
    lo_t_[i] = lo_s_[i] - tol * std::max(1.0, std::abs(lo_s_[i]));
    hi_t_[i] = hi_s_[i] + tol * std::max(1.0, std::abs(hi_s_[i]));
  }
  return true;
}

bool ActiveSetSolver::prepareRows(const QpView& p) {
  if (rows_ready_) return true;
  if (tiny_) return prepareRowsTiny(p);
  double* nr2 = gap_.data();  // scratch: the slack bounds are invalid until the next scan
  for (int i = 0; i < p.m; ++i) {
    const double* a = p.A + static_cast<std::ptrdiff_t>(i) * p.n;
    nr2[i] = dotN(a, a, p.n);
  }
  gaps_valid_ = false;
  if (!scaleRows(p, nr2)) return false;
  rows_ready_ = true;
  return true;
}

const double* ActiveSetSolver::tinyRowValues(const QpView& p) {
  // ax_ = scaled A·x from the column-major copy: n axpys of length m, which vectorise.
  const int n = p.n;
  const int m = p.m;
  const double* acol = acol_.data();
  const double* x = x_.data();
  double* value = ax_.data();
  for (int i = 0; i < m; ++i) value[i] = acol[i] * x[0];
  for (int j = 1; j < n; ++j) {
    const double xj = x[j];
    const double* col = acol + j * m;
    for (int i = 0; i < m; ++i) value[i] += col[i] * xj;
  }
  return value;
}

bool ActiveSetSolver::scaleRows(const QpView& p, const double* nr2) {
  // prepareRow for every row given its squared norm, in a loop without branches (it vectorises);
  // rows with a zero or non-finite norm then go through prepareRow, which reports bad ones.
  const int m = p.m;
  double* scale = row_scale_.data();
  double* lo_s = lo_s_.data();
  double* hi_s = hi_s_.data();
  // The problem's row scale: rows below negligible_row times the largest norm are the constant
  // 0 (prepareRow). NaN and inf do not count (they are reported below).
  double largest = 0.0;
  for (int i = 0; i < m; ++i) largest = std::max(largest, nr2[i] < kInf ? nr2[i] : 0.0);
  const double threshold = settings_.negligible_row * settings_.negligible_row * largest;
  negligible2_ = threshold;
  degenerate_rows_ = 0;
  bool odd = false;
  for (int i = 0; i < m; ++i) {
    const double sc = 1.0 / std::sqrt(nr2[i]);
    const double lo = p.lbA[i];
    const double hi = p.ubA[i];
    scale[i] = sc;
    lo_s[i] = lo > -kInfinity ? lo * sc : -kInf;
    hi_s[i] = hi < kInfinity ? hi * sc : kInf;
    odd |= !(nr2[i] > threshold && nr2[i] < kInf);
  }
  if (tiny_) {
    const double tol = settings_.primal_tolerance;
    double* lo_t = lo_t_.data();
    double* hi_t = hi_t_.data();
    for (int i = 0; i < m; ++i) {
      lo_t[i] = lo_s[i] - tol * std::max(1.0, std::abs(lo_s[i]));
      hi_t[i] = hi_s[i] + tol * std::max(1.0, std::abs(hi_s[i]));
    }
  }
  if (odd) {
    for (int i = 0; i < m; ++i) {
      if (!(nr2[i] > threshold && nr2[i] < kInf) && !prepareRow(p, i, nr2[i])) return false;
    }
  }
  return true;
}

bool ActiveSetSolver::dropDegenerateRows(int n) {
  // Equalities and warm-start guesses enter the working set before the first scan has found the
  // problem's row scale; a negligible row among them is no constraint and leaves again.
  bool dropped = false;
  for (int k = q_ - 1; k >= 0; --k) {
    const int idx = active_[k].index;
    if (idx >= n && row_scale_[idx - n] == 0.0) {
      removeActive(k);
      dropped = true;
    }
  }
  return dropped;
}

bool ActiveSetSolver::prepareRowsTiny(const QpView& p) {
  // As prepareRow for every row: the squared norms (one pass over the rows of A), the scales and
  // scaled bounds (scaleRows, which reports zero and non-finite rows), then the column-major
  // copy of the scaled rows (a second pass). Norms as a₀² then + aⱼ² in column order.
  const int m = p.m;
  double* nr2 = gap_.data();  // scratch: the tiny scan keeps no slack bounds
  withTinySize(p.n, [&](auto N) {
    constexpr int kN = decltype(N)::value;
    for (int i = 0; i < m; ++i) {
      const double* a = p.A + static_cast<std::ptrdiff_t>(i) * kN;
      double s = a[0] * a[0];
      for (int j = 1; j < kN; ++j) s = mulAdd(a[j], a[j], s);
      nr2[i] = s;
    }
  });
  if (!scaleRows(p, nr2)) return false;
  const double* scale = row_scale_.data();
  double* acol = acol_.data();
  withTinySize(p.n, [&](auto N) {
    constexpr int kN = decltype(N)::value;
    for (int i = 0; i < m; ++i) {
      const double* a = p.A + static_cast<std::ptrdiff_t>(i) * kN;
      for (int j = 0; j < kN; ++j) acol[j * m + i] = a[j] * scale[i];
    }
  });
  rows_ready_ = true;
  return true;
}

int ActiveSetSolver::bestRowTiny(const QpView& p, bool bland, double floor) {
  // Every row's value and score in one branch-free pass (tinyScanRows); then the row with the
  // largest score above floor among inactive rows (Bland: the first with a score above floor).
  const int n = p.n;
  const int m = p.m;
  double* score = gap_.data();  // the tiny scan keeps no slack bounds
  int first = -1;
  double top = 0.0;
  withTinySize(n, [&](auto N) {
    top = tinyScanRows<decltype(N)::value>(acol_.data(), m, x_.data(), lo_s_.data(), hi_s_.data(),
                                           lo_t_.data(), hi_t_.data(), ax_.data(), score, first);
  });
  // Working-set and implied rows do not compete. They sit on their bounds, so their score is 0
  // unless rounding put one beyond the tolerance: then it is zeroed and the max taken again.
  bool retake = false;
  for (int k = 0; k < q_; ++k) {
    const int i = active_[k].index - n;
    if (i >= 0 && score[i] != 0.0) {
      score[i] = 0.0;
      retake = true;
    }
  }
  for (int k = 0; k < implied_count_; ++k) {
    const int i = implied_[k] - n;
    if (i >= 0 && score[i] != 0.0) {
      score[i] = 0.0;
      retake = true;
    }
  }
  if (bland) {
    for (int i = 0; i < m; ++i) {
      if (score[i] > floor) return i;
    }
    return -1;
  }
  if (retake) top = firstMaxAbove(score, m, 0.0, first);
  return top > floor ? first : -1;
}

int ActiveSetSolver::mostViolated(const QpView& p, bool bland, ConstraintSide& side,
                                  double& violation) {
  const int n = p.n;
  const int m = p.m;
  const double tol = settings_.primal_tolerance;
  const double* x = x_.data();
  const ConstraintSide* side_of = side_of_.data();
  int best = -1;
  double best_v = 0.0;
  // Bland's rule takes the first violated index, otherwise the most violated one wins.
  auto take = [&](int idx, double v, ConstraintSide s, double lo, double hi) {
    if (bland ? best >= 0 : !(v > best_v)) return;
    violated_side_ = s;  // for an equality: the side it is violated on
    if (boundsEqual(lo, hi)) s = ConstraintSide::kEquality;  // a skipped (dependent) equality
    best_v = v;
    best = idx;
    side = s;
  };
  for (int i = 0; i < n; ++i) {
    if (side_of[i] != ConstraintSide::kInactive) continue;
    const double xi = x[i];
    if (xi < blo_[i]) {
      take(i, p.lb[i] - xi, ConstraintSide::kLower, p.lb[i], p.ub ? p.ub[i] : kInfinity);
    } else if (xi > bhi_[i]) {
      take(i, xi - p.ub[i], ConstraintSide::kUpper, p.lb ? p.lb[i] : -kInfinity, p.ub[i]);
    }
  }
  if (m > 0 && tiny_) {
    // Few variables (the plane QP): every row, branch-free, four rows at a time from a
    // column-major copy of the scaled rows (bestRowTiny; per-row dot products of 5 entries do not
    // vectorise).
    if (!rows_ready_) {
      if (!prepareRows(p)) return -1;  // bad_row_ says what was wrong
      if (degenerate_rows_ > 0 && dropDegenerateRows(n)) {
        restart_ = true;  // x belongs to the old working set
        return -1;
      }
    }
    const int row_best = bestRowTiny(p, bland, bland && best >= 0 ? kInf : best_v);
    if (row_best >= 0) {
      take(n + row_best, gap_[row_best],
           lo_s_[row_best] - ax_[row_best] > 0.0 ? ConstraintSide::kLower : ConstraintSide::kUpper,
           p.lbA[row_best], p.ubA[row_best]);
    }
  } else if (m > 0) {
    const bool full = scan_full_ || !gaps_valid_;
    double d = 0.0;
    if (full) {
      x_ref_.head(n) = x_.head(n);
    } else {
      d = (x_.head(n) - x_ref_.head(n)).norm();
    }
    const bool prepare = !rows_ready_;  // first pass of a solve: norms fused with the products
    if (prepare) {
      // One pass over A for every row's aᵀx and ‖a‖² (into ax_ and gap_), then the scales and
      // scaled bounds in a loop that vectorises; bad rows end the solve (bad_row_).
      for (int i = 0; i < m; ++i) {
        ax_[i] = dotAndNorm2(p.A + static_cast<std::ptrdiff_t>(i) * n, x, n, gap_[i]);
      }
      if (!scaleRows(p, gap_.data())) return -1;
      rows_ready_ = true;
      if (degenerate_rows_ > 0 && dropDegenerateRows(n)) {
        restart_ = true;  // x belongs to the old working set
        return -1;
      }
    }
    int evaluated = 0;
    for (int i = 0; i < m; ++i) {
      if (side_of[n + i] != ConstraintSide::kInactive) {
        gap_[i] = -kInf;  // working-set rows keep no slack bound
        continue;
      }
      double value;
      if (prepare) {
        value = ax_[i];
      } else {
        if (!full && gap_[i] > d) continue;  // its slack is positive: no product needed
        value = dotN(p.A + static_cast<std::ptrdiff_t>(i) * n, x, n);
      }
      ++evaluated;
      value *= row_scale_[i];
      const double lo_gap = value - lo_s_[i];
      const double hi_gap = hi_s_[i] - value;
      const double gap = std::min(lo_gap, hi_gap);  // scaled slack, negative when violated
      gap_[i] = gap - d;  // keeps slack(x') ≥ gap_[i] - ‖x' - x_ref_‖ for every later x'
      if (!(gap < 0.0)) continue;
      // Violated beyond the tolerance: (lo - aᵀx)/‖a‖ > tol·max(1, |lo|/‖a‖).
      if (lo_gap < 0.0) {
        if (-lo_gap > tol * std::max(1.0, std::abs(lo_s_[i])))
          take(n + i, -lo_gap, ConstraintSide::kLower, p.lbA[i], p.ubA[i]);
      } else if (-hi_gap > tol * std::max(1.0, std::abs(hi_s_[i]))) {
        take(n + i, -hi_gap, ConstraintSide::kUpper, p.lbA[i], p.ubA[i]);
      }
    }
    gaps_valid_ = true;
    // After a full pass the gaps are fresh. When a screened pass had to evaluate many rows (x
    // moved far from x_ref_), re-base next time so that the bound tightens again.
    scan_full_ = !full && 4 * evaluated > m;
  }
  violation = best_v;
  return best;
}

double ActiveSetSolver::maxViolation(const QpView& p, int& worst, bool values_current) {
  // Scaled violation of every constraint, active or not, at the current x_. A row whose slack
  // bound (gap_, see mostViolated) is positive is satisfied and needs no product: that bound is
  // a proof, |aᵀ(x - x_ref)| ≤ ‖a‖‖x - x_ref‖. Every other row is evaluated exactly.
  const int n = p.n;
  double worst_v = 0.0;
  worst = -1;
  auto check = [&](int idx, double value, double lo, double hi) {
    double v = 0.0;
    if (lo > -kInfinity) v = std::max(v, (lo - value) / std::max(1.0, std::abs(lo)));
    if (hi < kInfinity) v = std::max(v, (value - hi) / std::max(1.0, std::abs(hi)));
    if (v > worst_v) {
      worst_v = v;
      worst = idx;
    }
  };
  for (int i = 0; i < n; ++i) {
    check(i, x_[i], p.lb ? p.lb[i] : -kInfinity, p.ub ? p.ub[i] : kInfinity);
  }
  if (p.m > 0 && tiny_ && prepareRows(p)) {
    // The same check for every row without branches (it vectorises), into scratch; then the
    // first row with the largest violation, as the strict-max loop above would pick it.
    const int m = p.m;
    const double* value = values_current ? ax_.data() : tinyRowValues(p);
    const double* lo_s = lo_s_.data();
    const double* hi_s = hi_s_.data();
    double* v = gap_.data();  // the tiny scan keeps no slack bounds
    for (int i = 0; i < m; ++i) {
      const double lo = lo_s[i];
      const double hi = hi_s[i];
      const double tl = (lo - value[i]) / std::max(1.0, std::abs(lo));
      const double th = (value[i] - hi) / std::max(1.0, std::abs(hi));
      const double vl = lo > -kInfinity && 0.0 < tl ? tl : 0.0;
      v[i] = hi < kInfinity && vl < th ? th : vl;
    }
    int first = -1;
    worst_v = firstMaxAbove(v, m, worst_v, first);
    if (first >= 0) worst = n + first;
  } else if (p.m > 0 && prepareRows(p)) {
    const double d = gaps_valid_ ? (x_.head(n) - x_ref_.head(n)).norm() : kInf;
    for (int i = 0; i < p.m; ++i) {
      if (side_of_[n + i] == ConstraintSide::kInactive && gap_[i] > d) continue;
      const double value = dotN(p.A + static_cast<std::ptrdiff_t>(i) * n, x_.data(), n);
      check(n + i, value * row_scale_[i], lo_s_[i], hi_s_[i]);
    }
  }
  return worst_v;
}

void ActiveSetSolver::reuseWorkingSet(const QpView& p) {
  const int n = p.n;
  const int total = n + p.m;
  RowMap A(p.A, p.m, n);
  // Drop entries that no longer fit or whose row changed (from the back, so that earlier
  // positions stay put); remember the changed ones to re-add with their new normals.
  int readd = 0;
  for (int k = q_ - 1; k >= 0; --k) {
    const ActiveConstraint c = active_[k];
    bool keep = c.index < total;
    bool changed = false;
    if (keep) {
      const double lo = c.index < n ? (p.lb ? p.lb[c.index] : -kInfinity) : p.lbA[c.index - n];
      const double hi = c.index < n ? (p.ub ? p.ub[c.index] : kInfinity) : p.ubA[c.index - n];
      const bool eq = boundsEqual(lo, hi);
      if (c.side == ConstraintSide::kEquality)
        keep = eq;
      else if (eq)
        keep = false;  // re-added as an equality below
      else if (c.side == ConstraintSide::kLower)
        keep = lo > -kInfinity;
      else
        keep = hi < kInfinity;
      if (keep && c.index >= n) {
        // An unchanged row is not zero (zero rows never enter the working set).
        // Bitwise (memcmp vectorises and stops early): -0 vs 0 counts as changed, harmlessly.
        if (std::memcmp(A.row(c.index - n).data(), row_copy_.col(k).data(),
                        sizeof(double) * static_cast<std::size_t>(n)) != 0) {
          keep = false;
          changed = c.side != ConstraintSide::kEquality && !rowIsZero(p, c.index - n);
        }
      }
    }
    if (!keep) {
      if (changed) guess_copy_[readd++] = c;
      removeActive(k);
    }
  }
  std::fill(side_of_.begin(), side_of_.begin() + total, ConstraintSide::kInactive);
  for (int k = 0; k < q_; ++k) side_of_[active_[k].index] = active_[k].side;
  for (int k = readd - 1; k >= 0 && q_ < n; --k) {  // original order
    mapNormal(p, guess_copy_[k].index);
    appendActive(guess_copy_[k].index, guess_copy_[k].side, 0.0);
  }
  y_.head(q_).setZero();  // zero multipliers: dual feasible for any working set
}

QpResult ActiveSetSolver::solve(const QpView& problem, WarmStart warm) {
  if (warm == WarmStart::kPrevious && reusable_ && problem.H == nullptr && problem.n == n_) {
    return solveFrom(problem, nullptr, 0, true);  // keep the last working set and its Q, R
  }
  if (warm == WarmStart::kPrevious && previous_count_ > 0) {
    std::copy(previous_.begin(), previous_.begin() + previous_count_, guess_copy_.begin());
    return solveFrom(problem, guess_copy_.data(), previous_count_, false);
  }
  return solveFrom(problem, nullptr, 0, false);
}

QpResult ActiveSetSolver::solve(const QpView& problem, ActiveSetView guess) {
  const int count = std::min<int>(guess.size, static_cast<int>(guess_copy_.size()));
  std::copy(guess.items, guess.items + count, guess_copy_.begin());
  return solveFrom(problem, guess_copy_.data(), count, false);
}

QpResult ActiveSetSolver::solveFrom(const QpView& p, const ActiveConstraint* guess, int guess_count,
                                    bool reuse) {
  QpResult r;
  cert_count_ = 0;
  restart_ = false;
  if (!validate(p, r)) return r;
  if (p.H != nullptr) {
    const QpStatus fs = factorizeHessian(p.H, p.n);
    if (fs != QpStatus::kOptimal) {
      r.status = fs;
      return r;
    }
  }
  if (!factorized_ || n_ != p.n) {
    r.status = QpStatus::kInvalidInput;
    return r;
  }
  // Row norms and the NaN/inf scan of A happen in the first scan of the solve (fused with the
  // first A·x); a bad row ends the solve there.
  const int n = p.n;
  prepareBounds(p);
  rows_ready_ = false;
  bad_row_ = -1;
  if (!regularised_) {
    r = solveOnce(p, p.g, guess, guess_count, reuse);
  } else {
    r = solveRegularised(p, guess, guess_count);
    if (r.status == QpStatus::kNotConvex || r.status == QpStatus::kInvalidInput) return r;
  }
  // Objective with the caller's H and g (not the regularised ones).
  work_n2_.head(n).noalias() = H_.topLeftCorner(n, n) * x_.head(n);
  r.objective = 0.5 * x_.head(n).dot(work_n2_.head(n)) + VecMap(p.g, n).dot(x_.head(n));
  r.active_count = q_;
  if (r.status == QpStatus::kOptimal) {
    std::copy(active_.begin(), active_.begin() + q_, previous_.begin());
    previous_count_ = q_;
  }
  return r;
}

QpResult ActiveSetSolver::solveRegularised(const QpView& p, const ActiveConstraint* guess,
                                           int guess_count) {
  // H only positive semidefinite (or convex to the tolerance): Ruiz-equilibrate variables and
  // rows, then run the proximal point method on the scaled problem,
  //   x_{k+1} = argmin ½xᵀHx + gᵀx + ρ/2‖x − x_k‖²   (same constraints),
  // each round a strictly convex QP for our dual active-set method, warm-started from the last
  // round's working set with its Q, R (only g changes between rounds). See docs/qp.md.
  const int n = p.n;
  const int m = p.m;
  QpResult r;
  RowMatrixMap As(as_buf_.data(), m, n);
  auto Hs = Hs_.topLeftCorner(n, n);
  auto D = D_.head(n);
  auto E = E_.head(m);
  // Degenerate rows: a row whose norm is below negligible_row times the largest is the constant
  // 0 and stays a zero row (the scan then checks its bounds against 0); it is never scaled up.
  double max_nr = 0.0;
  for (int i = 0; i < m; ++i) {
    const double* a = p.A + static_cast<std::ptrdiff_t>(i) * n;
    const double nr = std::sqrt(dotN(a, a, n));
    E[i] = nr;
    if (std::isfinite(nr)) max_nr = std::max(max_nr, nr);
  }
  for (int i = 0; i < m; ++i) {
    const double* a = p.A + static_cast<std::ptrdiff_t>(i) * n;
    if (E[i] <= settings_.negligible_row * max_nr) {
      As.row(i).setZero();
    } else {
      As.row(i) = RowMap(a, 1, n);
    }
  }
  Hs = H_.topLeftCorner(n, n);
  D.setOnes();
  E.setOnes();
  // Ruiz: divide every column of the KKT matrix [H Aᵀ; A 0] by the square root of its max norm,
  // repeatedly; variables and rows end with comparable magnitudes.
  auto cn = work_n_.head(n);
  for (int it = 0; it < settings_.scaling_iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      double c = Hs.col(j).cwiseAbs().maxCoeff();
      if (m > 0) c = std::max(c, As.col(j).cwiseAbs().maxCoeff());
      cn[j] = c > 0.0 ? std::clamp(1.0 / std::sqrt(c), 1e-4, 1e4) : 1.0;
    }
    for (int i = 0; i < m; ++i) {
      const double c = As.row(i).cwiseAbs().maxCoeff();
      const double e = c > 0.0 ? std::clamp(1.0 / std::sqrt(c), 1e-4, 1e4) : 1.0;
      As.row(i) *= e;
      E[i] *= e;
    }
    for (int j = 0; j < n; ++j) {
      Hs.col(j) *= cn[j];
      Hs.row(j) *= cn[j];
      if (m > 0) As.col(j) *= cn[j];
      D[j] *= cn[j];
    }
  }
  auto gs = gs_.head(n);
  gs = D.cwiseProduct(VecMap(p.g, n));
  // Cost scaling: gradient and curvature of order one.
  double hmean = 0.0;
  for (int j = 0; j < n; ++j) hmean += Hs.col(j).cwiseAbs().maxCoeff();
  hmean /= n;
  const double cscale = std::max(hmean, gs.lpNorm<Eigen::Infinity>());
  cost_scale_ = cscale > 0.0 ? std::clamp(1.0 / cscale, 1e-4, 1e4) : 1.0;
  Hs *= cost_scale_;
  gs *= cost_scale_;
  for (int j = 0; j < n; ++j) {
    const double lo = p.lb ? p.lb[j] : -kInfinity;
    const double hi = p.ub ? p.ub[j] : kInfinity;
    lbs_[j] = isFiniteBound(lo) ? lo / D[j] : -kInfinity;
    ubs_[j] = isFiniteBound(hi) ? hi / D[j] : kInfinity;
  }
  for (int i = 0; i < m; ++i) {
    lbAs_[i] = isFiniteBound(p.lbA[i]) ? p.lbA[i] * E[i] : -kInfinity;
    ubAs_[i] = isFiniteBound(p.ubA[i]) ? p.ubA[i] * E[i] : kInfinity;
  }
  // ρ: the smallest of regularisation·10^k that makes H + ρI numerically positive definite.
  double rho = settings_.regularisation;
  while (!choleskyInverse(Hs_, n, rho)) {
    rho *= 10.0;
    if (rho > 1.0) {
      r.status = QpStatus::kNotConvex;
      factorized_ = false;
      return r;
    }
  }
  delta_ = rho;
  reusable_ = false;
  const QpView sv{
      n,           m,          nullptr, gs_.data(), as_buf_.data(), lbAs_.data(), ubAs_.data(),
      lbs_.data(), ubs_.data()};
  // The scaled problem is solved to the caller's tolerance; in the caller's units a bound
  // violation is then at most D_j times larger, a row's by ‖D a‖/‖a‖: kappa, used by the check.
  double kappa = std::max(1.0, D.maxCoeff());
  for (int i = 0; i < m; ++i) {
    const double* a = p.A + static_cast<std::ptrdiff_t>(i) * n;
    double nd = 0.0, na = 0.0;
    for (int j = 0; j < n; ++j) {
      nd += a[j] * a[j] * D[j] * D[j];
      na += a[j] * a[j];
    }
    if (na > 0.0 && As.row(i).squaredNorm() > 0.0) kappa = std::max(kappa, std::sqrt(nd / na));
  }
  prepareBounds(sv);
  rows_ready_ = false;
  bad_row_ = -1;
  x_prev_.head(n).setZero();
  int total = 0;
  const double stat_tol =
      settings_.proximal_tolerance * std::max(1.0, gs.lpNorm<Eigen::Infinity>());
  bool converged = false;
  std::fill(prox_mark_.begin(), prox_mark_.begin() + n + m, 0);
  int marked = 0;
  int failed_rounds = 0;
  for (int k = 0; k < settings_.max_proximal_iterations; ++k) {
    g_prox_.head(n) = gs - rho * x_prev_.head(n);
    r = solveOnce(sv, g_prox_.data(), guess, guess_count, k > 0);
    guess_count = 0;  // later rounds keep their own working set
    total += r.iterations;
    // A round that cannot be solved to the tolerance (iteration limit or failed check: cycling or
    // lost digits on a degenerate vertex) is limited by the conditioning of H̃ + ρI, about 1/ρ:
    // raise ρ tenfold (at most 3 times) and redo the round from the same centre, cold.
    if ((r.status == QpStatus::kIterationLimit || r.status == QpStatus::kNumericalFailure) &&
        failed_rounds < 3 && choleskyInverse(Hs_, n, 10.0 * rho)) {
      ++failed_rounds;
      rho *= 10.0;
      delta_ = rho;
      reusable_ = false;
      continue;
    }
    if (r.status != QpStatus::kOptimal) break;
    // Hx + g + Aᵀy = −ρ(x_{k+1} − x_k): the stationarity residual of the unregularised problem.
    auto d = work_n2_.head(n);
    d = x_.head(n) - x_prev_.head(n);
    const double step = d.lpNorm<Eigen::Infinity>();
    bool same_set = marked == q_;
    for (int i = 0; i < q_ && same_set; ++i) same_set = prox_mark_[active_[i].index] != 0;
    std::fill(prox_mark_.begin(), prox_mark_.begin() + n + m, 0);
    for (int i = 0; i < q_; ++i) prox_mark_[active_[i].index] = 1;
    marked = q_;
    x_prev_.head(n) = x_.head(n);
    if (rho * step <= stat_tol) {
      converged = true;
      break;
    }
    // Same working set twice: the rounds walk along d inside it, a step of ‖∇f‖/ρ each, which
    // is slow where the remaining gradient is small. Jump along d to the first constraint it
    // meets or to the minimum of f on the line, and continue the rounds from there.
    if (same_set) {
      const double t = extrapolationStep(sv, d);
      if (t > 0.0 && std::isfinite(t)) x_prev_.head(n) += t * d;
    }
  }
  if (r.status == QpStatus::kOptimal && !converged) r.status = QpStatus::kIterationLimit;
  r.iterations = total;
  r.regularised = true;
  // Back to the caller's units: x = D x̃, bound multipliers ỹ/(c D), row multipliers E ỹ / c.
  x_.head(n) = D.cwiseProduct(x_.head(n));
  for (int k = 0; k < q_; ++k) {
    const int idx = active_[k].index;
    y_[k] = idx < n ? y_[k] / (cost_scale_ * D[idx]) : y_[k] * E[idx - n] / cost_scale_;
  }
  // A ray of the scaled problem (Ã = E A D, x̃ = x/D) is one of the caller's: z = E z̃ on rows,
  // z̃/D on bounds (Σ zᵢaᵢ and Σ zᵢbᵢ are unchanged).
  for (int k = 0; k < cert_count_; ++k) {
    const int idx = cert_items_[k].index;
    cert_z_[k] = idx < n ? cert_z_[k] / D[idx] : cert_z_[k] * E[idx - n];
  }
  reusable_ = false;  // Q, R belong to the scaled problem
  // Our own check, on the caller's problem.
  prepareBounds(p);
  rows_ready_ = false;
  gaps_valid_ = false;
  bad_row_ = -1;
  int worst = -1;
  r.max_violation = maxViolation(p, worst);
  if (r.status == QpStatus::kOptimal &&
      r.max_violation > 10.0 * settings_.primal_tolerance * kappa) {
    r.status = QpStatus::kNumericalFailure;
    r.violated_constraint = worst;
  }
  return r;
}

double ActiveSetSolver::extrapolationStep(const QpView& p, Eigen::Ref<const Eigen::VectorXd> d) {
  // Largest t ≥ 0 with x + t·d feasible for every constraint outside the working set, and no
  // larger than the minimiser of f(x + t·d). The working set holds along d (x and x − d both
  // satisfy it with equality).
  const int n = p.n;
  auto hd = coef_.head(n);
  hd.noalias() = Hs_.topLeftCorner(n, n) * d;
  const double dhd = d.dot(hd);
  auto grad = rhs_.head(n);
  grad.noalias() = Hs_.topLeftCorner(n, n) * x_.head(n);
  grad += VecMap(p.g, n);
  const double gd = grad.dot(d);
  if (!(gd < 0.0)) return 0.0;
  double t = dhd > 0.0 ? -gd / dhd : kInf;
  // Constraints that d hardly moves do not block: the centre of a proximal round need not be
  // feasible, the jump only has to be a good guess.
  const double tiny = 1e-6 * d.lpNorm<Eigen::Infinity>();
  auto ratio = [&](double value, double rate, double lo, double hi) {
    if (rate < -tiny && lo > -kInfinity) t = std::min(t, std::max(0.0, (lo - value) / rate));
    if (rate > tiny && hi < kInfinity) t = std::min(t, std::max(0.0, (hi - value) / rate));
  };
  for (int j = 0; j < n; ++j) {
    if (side_of_[j] != ConstraintSide::kInactive) continue;
    ratio(x_[j], d[j], p.lb ? p.lb[j] : -kInfinity, p.ub ? p.ub[j] : kInfinity);
  }
  for (int i = 0; i < p.m; ++i) {
    if (side_of_[n + i] != ConstraintSide::kInactive) continue;
    const double* a = p.A + static_cast<std::ptrdiff_t>(i) * n;
    ratio(dotN(a, x_.data(), n), dotN(a, d.data(), n), p.lbA[i], p.ubA[i]);
  }
  return t;
}

QpResult ActiveSetSolver::solveOnce(const QpView& p, const double* g, const ActiveConstraint* guess,
                                    int guess_count, bool reuse) {
  QpResult r;
  const int n = p.n;
  const int total = n + p.m;
  const int max_iter = settings_.max_iterations > 0 ? settings_.max_iterations : 5 * total + 100;
  if (tiny_) {
    const int ldl = static_cast<int>(Linv_.outerStride());
    withTinySize(
        n, [&](auto N) { fixedLowerMul<decltype(N)::value>(Linv_.data(), ldl, g, v_.data()); });
  } else {
    v_.head(n).noalias() = Linv_.topLeftCorner(n, n).triangularView<Eigen::Lower>() * VecMap(g, n);
  }
  dual_valid_ = 0;    // new bounds and v: no entry of the dual candidate is kept
  scan_full_ = true;  // new data (or new g): no slack bound is known yet
  gaps_valid_ = false;
  implied_count_ = 0;  // side_of_ is reset below
  if (reuse && reusable_) {
    reuseWorkingSet(p);
  } else {
    std::fill(side_of_.begin(), side_of_.begin() + total, ConstraintSide::kInactive);
    q_ = 0;
  }

  auto lowerOf = [&](int i) { return i < n ? (p.lb ? p.lb[i] : -kInfinity) : p.lbA[i - n]; };
  auto upperOf = [&](int i) { return i < n ? (p.ub ? p.ub[i] : kInfinity) : p.ubA[i - n]; };
  // Equalities are always in the working set; a dependent one is skipped here and, if it is
  // inconsistent with the others, shows up as violated below (reported infeasible).
  for (int i = 0; i < total; ++i) {
    if (side_of_[i] == ConstraintSide::kInactive && boundsEqual(lowerOf(i), upperOf(i))) {
      if (i >= n && rowIsZero(p, i - n)) continue;  // zero row: checked in the first scan
      mapNormal(p, i);
      appendActive(i, ConstraintSide::kEquality, 0.0);
    }
  }
  for (int k = 0; k < guess_count && q_ < n; ++k) {
    const ActiveConstraint c = guess[k];
    if (c.index < 0 || c.index >= total || side_of_[c.index] != ConstraintSide::kInactive) continue;
    if (c.index >= n && rowIsZero(p, c.index - n)) continue;
    if (c.side == ConstraintSide::kLower && !(lowerOf(c.index) > -kInfinity)) continue;
    if (c.side == ConstraintSide::kUpper && !(upperOf(c.index) < kInfinity)) continue;
    if (c.side != ConstraintSide::kLower && c.side != ConstraintSide::kUpper) continue;
    mapNormal(p, c.index);
    appendActive(c.index, c.side, 0.0);
  }

  const double dtol = settings_.dual_tolerance;
  int stalls = 0;
  bool bland = false;
  int refactorizations = 0;
  int it = 0;
  while (true) {
    if (it >= max_iter) {
      r.status = QpStatus::kIterationLimit;
      break;
    }
    ++it;
    computeDualCandidate(p);
    // Step from y toward y*; the first inequality multiplier to change sign blocks.
    double tmin = 1.0;
    int block = -1;
    for (int k = 0; k < q_; ++k) {
      const ConstraintSide s = active_[k].side;
      const double ys = ystar_[k];
      const bool wrong =
          (s == ConstraintSide::kLower && ys > dtol) || (s == ConstraintSide::kUpper && ys < -dtol);
      if (!wrong) continue;
      const double yk = y_[k];
      double t = yk / (yk - ys);
      t = std::clamp(t, 0.0, 1.0);
      if (block < 0 || t < tmin ||
          (bland && t == tmin && active_[k].index < active_[block].index)) {
        tmin = t;
        block = k;
      }
    }
    if (block >= 0) {
      for (int k = 0; k < q_; ++k) y_[k] += tmin * (ystar_[k] - y_[k]);
      y_[block] = 0.0;
      removeActive(block);
      stalls = tmin <= 1e-14 ? stalls + 1 : 0;
      if (stalls > settings_.stall_iterations) bland = true;
      continue;
    }
    y_.head(q_) = ystar_.head(q_);
    computePrimal(g);
    ConstraintSide side = ConstraintSide::kInactive;
    double violation = 0.0;
    const int j = mostViolated(p, bland, side, violation);
    if (restart_) {  // a negligible row left the working set: new dual candidate
      restart_ = false;
      continue;
    }
    if (bad_row_ >= 0) {  // NaN/inf in A, or a zero row whose bounds exclude 0
      r.status = bad_row_infeasible_ ? QpStatus::kInfeasible : QpStatus::kInvalidInput;
      r.violated_constraint = bad_row_;
      q_ = 0;  // the working set may hold that row's NaN normal: never reuse it
      reusable_ = false;
      r.iterations = it;
      return r;
    }
    if (j < 0) {
      // Our own check of the result: every constraint, active ones included.
      int worst = -1;
      double maxv = maxViolation(p, worst, /*values_current=*/true);  // x of the last scan
      // Working constraints off their bounds by rounding (x = −L⁻ᵀ(v + QRy) loses digits when
      // H is ill-conditioned): a step of iterative refinement on the working set's equations.
      for (int k = 0; k < 2 && maxv > settings_.primal_tolerance; ++k) {
        refineWorkingSet(p);
        maxv = maxViolation(p, worst);
      }
      r.max_violation = maxv;
      if (maxv <= 10.0 * settings_.primal_tolerance) {
        r.status = QpStatus::kOptimal;
        break;
      }
      if (refactorizations < 2) {  // lost accuracy in the updates: rebuild Q, R and go on
        ++refactorizations;
        refactorize(p);
        continue;
      }
      r.status = QpStatus::kNumericalFailure;
      r.violated_constraint = worst;
      break;
    }
    // Add j. If its normal depends on the working set, move along the dual ray that keeps x
    // fixed until a multiplier of the working set reaches zero; no such multiplier means the
    // constraints cannot all hold (primal infeasible), and the ray is the certificate. A
    // violated equality (skipped at the start as dependent) moves the same way, in the direction
    // of its violation, and enters as an equality.
    const ConstraintSide dir = side == ConstraintSide::kEquality ? violated_side_ : side;
    const double sigma = dir == ConstraintSide::kUpper ? 1.0 : -1.0;
    double yj = 0.0;
    mapNormal(p, j);
    bool infeasible = false;
    while (!appendActive(j, side, yj)) {
      double tray = std::numeric_limits<double>::infinity();
      int kb = -1;
      for (int k = 0; k < q_; ++k) {
        const ConstraintSide s = active_[k].side;
        if (s == ConstraintSide::kEquality) continue;
        const double d = -sigma * coef_[k];
        if ((s == ConstraintSide::kLower && d > dtol) ||
            (s == ConstraintSide::kUpper && d < -dtol)) {
          const double t = std::max(0.0, -y_[k] / d);
          if (kb < 0 || t < tray || (bland && t == tray && active_[k].index < active_[kb].index)) {
            tray = t;
            kb = k;
          }
        }
      }
      if (kb < 0) {
        infeasible = true;
        break;
      }
      for (int k = 0; k < q_; ++k) y_[k] -= tray * sigma * coef_[k];
      yj += sigma * tray;
      y_[kb] = 0.0;
      removeActive(kb);
      stalls = tray <= 1e-14 ? stalls + 1 : 0;
      if (stalls > settings_.stall_iterations) bland = true;
      if (++it >= max_iter) break;
    }
    if (infeasible) {
      // The ray proves a violation of −Σ zᵢbᵢ (row j's units): the violation j would have if
      // the working set held exactly. Within the tolerance, j's violation at x is rounding in
      // x (ill-conditioned H) and j is implied by the working set: not infeasible. It is left
      // out of the scans of this solve; the final check still evaluates it.
      const double implied = storeRayCertificate(p, j, dir, sigma);
      const double jscale = j < n ? 1.0 : row_scale_[j - n];
      const double bj = bound(p, j, dir) * jscale;
      if (implied * jscale <= settings_.primal_tolerance * std::max(1.0, std::abs(bj))) {
        cert_count_ = 0;
        side_of_[j] = dir;
        implied_[implied_count_++] = j;
        continue;
      }
      r.status = QpStatus::kInfeasible;
      r.violated_constraint = j;
      r.max_violation = violation;
      break;
    }
  }
  r.iterations = it;
  reusable_ = true;  // Q, R match active_ whatever the outcome
  if (r.status != QpStatus::kOptimal && r.status != QpStatus::kInfeasible) {
    int worst = -1;
    r.max_violation = maxViolation(p, worst);
    if (r.violated_constraint < 0) r.violated_constraint = worst;
    if (bad_row_ >= 0) {  // found by maxViolation: the loop ended before its first scan
      r.status = bad_row_infeasible_ ? QpStatus::kInfeasible : QpStatus::kInvalidInput;
      r.violated_constraint = bad_row_;
      q_ = 0;
      reusable_ = false;
    }
  }
  return r;
}

void ActiveSetSolver::refineWorkingSet(const QpView& p) {
  // With r = A_W x − b_W (exact products): A_W x(y) = −RᵀQᵀv − RᵀR y, so y + (RᵀR)⁻¹r puts the
  // working set on its bounds, and x moves by −L⁻ᵀQ R⁻ᵀr.
  const int n = n_;
  const int q = q_;
  if (q == 0) return;
  auto z = rhs_.head(q);
  for (int k = 0; k < q; ++k) {
    const ActiveConstraint& c = active_[k];
    const double b =
        bound(p, c.index,
              c.side == ConstraintSide::kUpper ? ConstraintSide::kUpper : ConstraintSide::kLower);
    const double value =
        c.index < n ? x_[c.index]
                    : dotN(p.A + static_cast<std::ptrdiff_t>(c.index - n) * n, x_.data(), n);
    z[k] = value - b;
  }
  auto Rq = R_.topLeftCorner(q, q);
  Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(z);
  auto dy = coef_.head(q);
  dy = z;
  Rq.triangularView<Eigen::Upper>().solveInPlace(dy);
  y_.head(q) += dy;
  auto w = work_n_.head(n);
  w.noalias() = Q_.topLeftCorner(n, q) * z;
  x_.head(n).noalias() -= Linv_.topLeftCorner(n, n).triangularView<Eigen::Lower>().transpose() * w;
}

double ActiveSetSolver::storeRayCertificate(const QpView& p, int j, ConstraintSide side_j,
                                            double sigma) {
  // The dual ray (y_W, y_j) += t·(−σp, σ) with a_j = A_Wᵀp: Σ zᵢaᵢ = σ(a_j − A_Wᵀp) = 0, and
  // Σ zᵢbᵢ = −σ(a_jᵀx − b_j) < 0 at the current x (the working set holds there). Entries of the
  // wrong sign within the dual tolerance are clamped (the ray found no blocking multiplier).
  for (int k = 0; k < q_; ++k) {
    double z = -sigma * coef_[k];
    if (active_[k].side == ConstraintSide::kLower) z = std::min(z, 0.0);
    if (active_[k].side == ConstraintSide::kUpper) z = std::max(z, 0.0);
    cert_items_[k] = active_[k];
    cert_z_[k] = z;
  }
  cert_items_[q_] = {j, side_j};
  cert_z_[q_] = sigma;
  cert_count_ = q_ + 1;
  double beta = 0.0;
  for (int k = 0; k < cert_count_; ++k) {
    const double z = cert_z_[k];
    if (z != 0.0) {
      beta += z * bound(p, cert_items_[k].index,
                        z > 0.0 ? ConstraintSide::kUpper : ConstraintSide::kLower);
    }
  }
  return -beta;
}

bool ActiveSetSolver::infeasibilityCertificate(Eigen::Ref<Eigen::VectorXd> bound_z,
                                               Eigen::Ref<Eigen::VectorXd> row_z) const {
  bound_z.setZero();
  row_z.setZero();
  for (int k = 0; k < cert_count_; ++k) {
    const int idx = cert_items_[k].index;
    if (idx < bound_z.size()) {
      bound_z[idx] += cert_z_[k];
    } else if (idx - bound_z.size() < row_z.size()) {
      row_z[idx - bound_z.size()] += cert_z_[k];
    }
  }
  return cert_count_ > 0;
}

void ActiveSetSolver::multipliers(Eigen::Ref<Eigen::VectorXd> bound_y,
                                  Eigen::Ref<Eigen::VectorXd> row_y) const {
  bound_y.setZero();
  row_y.setZero();
  for (int k = 0; k < q_; ++k) {
    const int idx = active_[k].index;
    if (idx < bound_y.size()) {
      bound_y[idx] = y_[k];
    } else if (idx - bound_y.size() < row_y.size()) {
      row_y[idx - bound_y.size()] = y_[k];
    }
  }
}

}  // namespace hri::qp
