#pragma once
// ActiveSetSolver: a dual active-set method (Goldfarb-Idnani family, written in the
// least-distance form used by DAQP) for dense strictly convex QPs. See docs/qp.md.
//
// Workspace is allocated once, in the constructor, for the largest problem it will see; solve()
// then allocates nothing. The Hessian is factorised by factorizeHessian() (or by solve() when the
// view carries H) and reused across solves, since the MPC and the plane QPs keep H fixed.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "planning/qp/active_set.hpp"
#include "planning/qp/qp_problem.hpp"

namespace hri::qp {

enum class QpStatus : std::uint8_t {
  kOptimal,
  kInfeasible,  // primal infeasible: violated_constraint names a row/bound that cannot hold
  kIterationLimit,
  kNumericalFailure,  // the result failed our own feasibility / optimality check
  kInvalidInput,      // sizes beyond capacity, NaN/inf data, H not factorised, ...
  kNotConvex,         // H not positive definite and regularisation is off
};
const char* toString(QpStatus s);

struct QpSettings {
  int max_iterations = 0;               // 0: 5·(n+m) + 100
  double primal_tolerance = 1e-9;       // on |aᵀx - b| / ‖a‖, relative to max(1, |b|/‖a‖)
  double dual_tolerance = 1e-12;        // sign tolerance on multipliers
  double dependency_tolerance = 1e-11;  // relative pivot below which a normal is dependent
  // H not positive definite to working precision but convex to convexity_tolerance (H + τ·s·I
  // positive definite, s = max(1, max Hᵢᵢ)): scale the problem (scaling_iterations of Ruiz) and
  // iterate the proximal point method with ρ = regularisation (×10 until H + ρI factorises) until
  // ρ‖x_{k+1} − x_k‖∞ ≤ proximal_tolerance·max(1, ‖g‖∞). regularisation = 0: kNotConvex.
  double regularisation = 1e-6;
  double convexity_tolerance = 1e-4;
  int scaling_iterations = 10;
  double proximal_tolerance = 1e-10;
  int max_proximal_iterations = 500;
  // A row whose norm is at most this times the largest row norm is the constant 0 (checked
  // against its bounds), never normalised into a constraint.
  double negligible_row = 1e-12;
  int stall_iterations = 20;  // zero-progress iterations before switching to Bland's rule
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;
  double objective = 0.0;
  double max_violation = 0.0;    // max scaled primal violation of the returned x
  int violated_constraint = -1;  // for kInfeasible / kNumericalFailure (index convention above)
  int active_count = 0;
  bool regularised = false;
};

enum class WarmStart : std::uint8_t { kCold, kPrevious };

class ActiveSetSolver {
 public:
  ActiveSetSolver(int max_variables, int max_rows, QpSettings settings = {});

  // Cholesky of H (n×n, symmetric). Call once per Hessian; solve() with view.H == nullptr reuses
  // it.
  QpStatus factorizeHessian(const double* H, int n);

  // Solve with a cold start or from the previous solve's active set.
  QpResult solve(const QpView& problem, WarmStart warm = WarmStart::kCold);
  // Solve from a given active set (e.g. the previous one shifted by one MPC step). Entries that
  // do not fit the problem (out of range, infinite side, dependent) are skipped.
  QpResult solve(const QpView& problem, ActiveSetView guess);

  // Solution of the last solve (n entries) and its multipliers: for each active constraint, the
  // signed multiplier y with H x + g + Σ yᵢ aᵢ = 0 (y ≤ 0 on a lower side, ≥ 0 on an upper side).
  Eigen::Ref<const Eigen::VectorXd> x() const { return x_.head(n_); }
  ActiveSetView activeSet() const { return {active_.data(), q_}; }
  double multiplier(int k) const { return y_[k]; }  // k-th entry of activeSet()
  // Full multiplier vectors in index convention (bounds then rows), zeros where inactive.
  void multipliers(Eigen::Ref<Eigen::VectorXd> bound_y, Eigen::Ref<Eigen::VectorXd> row_y) const;

  // After kInfeasible: a dual ray z (bounds then rows, the multipliers' sign convention: z ≤ 0 on
  // a lower side, ≥ 0 on an upper side) with Σ zᵢaᵢ ≈ 0 and Σ zᵢbᵢ < 0, which proves that no x
  // satisfies the constraints (check it with checkInfeasibilityCertificate). False, and zeros,
  // when the solve gave none: an empty interval lb > ub is its own proof.
  bool infeasibilityCertificate(Eigen::Ref<Eigen::VectorXd> bound_z,
                                Eigen::Ref<Eigen::VectorXd> row_z) const;

  int maxVariables() const { return nmax_; }
  int maxRows() const { return mmax_; }
  const QpSettings& settings() const { return settings_; }
  QpSettings& settings() { return settings_; }

 private:
  QpResult solveFrom(const QpView& p, const ActiveConstraint* guess, int guess_count,
                     bool reuse_factorization);
  QpResult solveRegularised(const QpView& p, const ActiveConstraint* guess, int guess_count);
  // Step along d for the proximal rounds' extrapolation (see solveRegularised).
  double extrapolationStep(const QpView& p, Eigen::Ref<const Eigen::VectorXd> d);
  // Cholesky of M + shift·I into L⁻¹ (Linv_); false when a pivot is not positive.
  bool choleskyInverse(const Eigen::MatrixXd& M, int n, double shift);
  QpResult solveOnce(const QpView& p, const double* g, const ActiveConstraint* guess,
                     int guess_count, bool reuse_factorization);
  // Keeps the working set of the last solve and its Q, R for the entries whose normals are
  // unchanged in `p`; the others are dropped and re-added (warm start without a rebuild).
  void reuseWorkingSet(const QpView& p);
  bool validate(const QpView& p, QpResult& r) const;
  // Normal of constraint `idx` mapped by L⁻¹ into mapped_ (n entries).
  void mapNormal(const QpView& p, int idx);
  double bound(const QpView& p, int idx, ConstraintSide side) const;
  // Appends constraint idx using mapped_. Returns false if dependent (then coef_ holds p with
  // mapped ≈ M_W p).
  bool appendActive(int idx, ConstraintSide side, double y0);
  void removeActive(int k);
  template <int N>
  void removeActiveTiny(int k);  // removeActive for N ≤ kTinyVariables variables
  void refactorize(const QpView& p);
  void computeDualCandidate(const QpView& p);  // ystar_ for the current working set
  void computePrimal(const double* g);         // x_ from y_
  // Per-solve violation thresholds of the bounds.
  void prepareBounds(const QpView& p);
  // Norm and scaled bounds of row i (and its NaN/inf check). False for a bad row (non-finite, or
  // a zero row whose bounds exclude 0), recorded in bad_row_.
  bool prepareRow(const QpView& p, int i, double norm2);
  bool prepareRows(const QpView& p);      // every row, unless the first scan has done it
  bool prepareRowsTiny(const QpView& p);  // the same for tiny_, and the column-major copy
  bool scaleRows(const QpView& p, const double* norm2);  // prepareRow for all rows, vectorised
  bool rowIsZero(const QpView& p, int row) const;
  // Removes working-set rows that the first scan found negligible; true if any.
  bool dropDegenerateRows(int n);
  // One step of iterative refinement of x_, y_ on the working set's equations.
  void refineWorkingSet(const QpView& p);
  // Stores the dual ray of a failed addition of j (coef_ = p) as the certificate; returns the
  // violation it proves, −Σ zᵢbᵢ.
  double storeRayCertificate(const QpView& p, int j, ConstraintSide side_j, double sigma);
  const double* tinyRowValues(const QpView& p);  // scaled A·x into ax_ (tiny_ only)
  // Tiny path: scans every row at x_ (values into ax_, scores into gap_) and returns the inactive
  // row with the largest score above floor (Bland: the first above floor), or -1.
  [[gnu::noinline]] int bestRowTiny(const QpView& p, bool bland, double floor);
  // Most violated inactive constraint (scaled); returns index or -1 and its side and violation.
  // Rows whose slack bound says they cannot be violated at the current x are not evaluated.
  int mostViolated(const QpView& p, bool bland, ConstraintSide& side, double& violation);
  // Exact scaled violation of every constraint (active ones included) at x_; recomputes A·x
  // unless values_current (tiny path: ax_ holds the last scan's values, taken at this x_).
  double maxViolation(const QpView& p, int& worst, bool values_current = false);

  QpSettings settings_;
  int nmax_, mmax_;
  int n_ = 0;  // size of the current factorisation
  bool factorized_ = false;
  bool regularised_ = false;
  double delta_ = 0.0;  // regularisation added to H

  Eigen::MatrixXd H_;     // copy of H (for the objective and proximal iterations)
  Eigen::MatrixXd Linv_;  // L⁻¹, lower triangular, H (+δI) = L Lᵀ
  Eigen::MatrixXd Q_;     // orthonormal basis of the mapped active normals (n × q)
  Eigen::MatrixXd R_;     // upper triangular, [L⁻¹ a_W] = Q R
  Eigen::VectorXd v_;     // L⁻¹ g
  Eigen::VectorXd x_, ax_, row_scale_, y_, ystar_, rhs_, coef_, mapped_, work_n_, work_n2_;
  Eigen::VectorXd g_prox_, x_prev_;
  // Robust path (solveRegularised): the scaled problem, x = D x̃, rows scaled by E, cost by
  // cost_scale_. as_buf_ is m×n row-major with stride n (a QpView's A).
  using RowMatrixMap = Eigen::Map<RowMatrixXd>;
  Eigen::MatrixXd Hs_;
  Eigen::VectorXd as_buf_, gs_, lbs_, ubs_, lbAs_, ubAs_, D_, E_;
  double cost_scale_ = 1.0;
  std::vector<std::uint8_t> prox_mark_;  // working set of the last proximal round, per index
  // Row bounds in scaled units (lbA/‖a‖, ubA/‖a‖; ±inf where a side is absent), and the bound
  // thresholds on x (lb, ub moved out by the tolerance).
  Eigen::VectorXd lo_s_, hi_s_, blo_, bhi_;
  // Slack screening: for every inactive row, its scaled distance to violation at any x is at
  // least gap_[i] - ‖x - x_ref_‖ (|aᵀΔx| ≤ ‖a‖‖Δx‖), so rows with gap_[i] > ‖x - x_ref_‖
  // need no product. -inf forces an evaluation (rows just dropped from the working set).
  Eigen::VectorXd gap_, x_ref_;
  bool scan_full_ = true;  // next scan evaluates every row and re-bases x_ref_
  // At most kTinyVariables variables: the scan evaluates every row from acol_ (column-major copy
  // of the scaled rows, m·n) instead of screening; gap_ then holds scores, not slack bounds.
  static constexpr int kTinyVariables = 8;
  bool tiny_ = false;
  Eigen::VectorXd acol_;
  Eigen::VectorXd lo_t_, hi_t_;  // tiny_: lo_s_, hi_s_ moved out by the tolerance
  bool gaps_valid_ = false;      // gap_ and x_ref_ belong to the current problem data
  bool rows_ready_ = false;      // row_scale_, lo_s_, hi_s_ computed for the current problem
  int bad_row_ = -1;             // set by prepareRow
  bool bad_row_infeasible_ = false;
  double negligible2_ = 0.0;  // squared row norm at or below which a row is the constant 0
  int degenerate_rows_ = 0;   // rows found negligible by the last scaleRows
  bool restart_ = false;      // the first scan changed the working set: recompute
  ConstraintSide violated_side_ = ConstraintSide::kInactive;  // of mostViolated's pick
  Eigen::MatrixXd row_copy_;  // column k: the A row of working-set entry k (rows only)
  Eigen::VectorXd raw_row_;   // the A row last mapped by mapNormal
  bool raw_is_row_ = false;
  bool reusable_ = false;                   // Q, R and active_ belong to the current factorisation
  std::vector<ActiveConstraint> active_;    // working set, q_ entries used
  std::vector<ActiveConstraint> previous_;  // active set saved for WarmStart::kPrevious
  std::vector<ActiveConstraint> guess_copy_;  // scratch for warm starts
  std::vector<ConstraintSide> side_of_;       // per constraint index
  int q_ = 0;
  int previous_count_ = 0;
  std::vector<int> implied_;  // constraints found implied by the working set (left out of scans)
  int implied_count_ = 0;
  std::vector<ActiveConstraint> cert_items_;  // infeasibility certificate (cert_count_ entries)
  Eigen::VectorXd cert_z_;
  int cert_count_ = 0;
  // Tiny path: R⁻ᵀb_W and Qᵀv of the first dual_valid_ working-set entries, kept between dual
  // candidates (entry k depends only on entries 0..k).
  Eigen::VectorXd dual_rb_, dual_qv_;
  int dual_valid_ = 0;
};

}  // namespace hri::qp
