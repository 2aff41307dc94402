#pragma once
// KKT residuals of a QP solution: how far (x, y) is from satisfying the optimality conditions;
// and the check of an infeasibility certificate. Diagnostics for tests and tools (they
// allocate), not for the real-time path.
#include <Eigen/Core>

#include "planning/qp/qp_problem.hpp"

namespace hri::qp {

struct KktResiduals {
  double stationarity = 0.0;  // ‖Hx + g + yᵀ_b + Aᵀy_A‖∞ / max(1, ‖Hx‖∞, ‖g‖∞, ‖Aᵀy‖∞)
  double primal = 0.0;           // max scaled bound/row violation
  double dual = 0.0;             // max multiplier of the wrong sign (relative to ‖y‖∞)
  double complementarity = 0.0;  // max |yᵢ|·|distance of constraint i to its bound| (relative)
  double max() const;
};

// y_bounds (n) and y_rows (m) use the solver's convention: H x + g + y_b + Aᵀ y_A = 0,
// y ≤ 0 where a lower bound holds, y ≥ 0 where an upper bound holds.
KktResiduals computeKktResiduals(const QpView& p, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y_bounds, const Eigen::VectorXd& y_rows);

// A dual ray z (bounds then rows, z ≤ 0 using a lower bound, ≥ 0 an upper one) proves that no x
// satisfies the constraints when r = z_b + Aᵀz_A = 0 and β = Σ zᵢ·bᵢ(side of zᵢ) < 0: every x
// would give 0 = zᵀ(constraint values) ≤ β. With r ≈ 0, some constraint is violated by at
// least about −β/‖z‖₁ (in its own units) wherever x is.
struct CertificateCheck {
  double residual = 0.0;  // ‖r‖∞ / (‖z‖∞ · max(1, largest |A entry|))
  double violation_bound = 0.0;  // −β / ‖z‖₁ (> 0 for a proof; −inf if β needs an infinite bound)
  bool empty_interval = false;  // some lb > ub: a proof without z
  bool valid = false;           // residual ≤ 1e-8 and violation_bound > tolerance, or empty
};
CertificateCheck checkInfeasibilityCertificate(const QpView& p, const Eigen::VectorXd& z_bounds,
                                               const Eigen::VectorXd& z_rows,
                                               double tolerance = 1e-9);
// The same without allocating: `work` (at least n entries) holds r.
CertificateCheck checkInfeasibilityCertificate(const QpView& p, const Eigen::VectorXd& z_bounds,
                                               const Eigen::VectorXd& z_rows, double tolerance,
                                               Eigen::VectorXd& work);

}  // namespace hri::qp
