#pragma once
// KKT residuals of a QP solution: how far (x, y) is from satisfying the optimality conditions.
// A diagnostic for tests and tools (allocates), not for the real-time path.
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

}  // namespace hri::qp
