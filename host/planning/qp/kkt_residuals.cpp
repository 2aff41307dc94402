#include "planning/qp/kkt_residuals.hpp"

#include <algorithm>
#include <cmath>

namespace hri::qp {

double KktResiduals::max() const {
  return std::max(std::max(stationarity, primal), std::max(dual, complementarity));
}

KktResiduals computeKktResiduals(const QpView& p, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y_bounds, const Eigen::VectorXd& y_rows) {
  const int n = p.n;
  const int m = p.m;
  Eigen::Map<const Eigen::MatrixXd> H(p.H, n, n);
  Eigen::Map<const Eigen::VectorXd> g(p.g, n);
  Eigen::Map<const RowMatrixXd> A(p.A, m, n);
  KktResiduals k;
  const Eigen::VectorXd hx = H * x;
  const Eigen::VectorXd aty =
      m > 0 ? Eigen::VectorXd(A.transpose() * y_rows) : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
  const double scale =
      std::max({1.0, hx.lpNorm<Eigen::Infinity>(), g.lpNorm<Eigen::Infinity>(),
                aty.lpNorm<Eigen::Infinity>(), y_bounds.lpNorm<Eigen::Infinity>()});
  k.stationarity = (hx + g + y_bounds + aty).lpNorm<Eigen::Infinity>() / scale;
  const double yscale = std::max(
      {1.0, y_bounds.lpNorm<Eigen::Infinity>(), m > 0 ? y_rows.lpNorm<Eigen::Infinity>() : 0.0});

  auto constraint = [&](double value, double lo, double hi, double row_norm, double y) {
    const double s = row_norm > 0.0 ? 1.0 / row_norm : 1.0;
    const bool has_lo = lo > -kInfinity;
    const bool has_hi = hi < kInfinity;
    if (has_lo) k.primal = std::max(k.primal, (lo - value) * s / std::max(1.0, std::abs(lo) * s));
    if (has_hi) k.primal = std::max(k.primal, (value - hi) * s / std::max(1.0, std::abs(hi) * s));
    // Sign: y < 0 needs a lower bound, y > 0 an upper bound; no bound, no multiplier.
    const bool equality = has_lo && has_hi && hi - lo <= 1e-14 * std::max(1.0, std::abs(lo));
    if (!equality) {
      if (y > 0.0 && !has_hi) k.dual = std::max(k.dual, y / yscale);
      if (y < 0.0 && !has_lo) k.dual = std::max(k.dual, -y / yscale);
    }
    double gap = 0.0;
    if (y < 0.0 && has_lo) gap = std::abs(value - lo) * s;
    if (y > 0.0 && has_hi) gap = std::abs(value - hi) * s;
    k.complementarity = std::max(k.complementarity, std::abs(y) * row_norm * gap / yscale);
  };
  for (int i = 0; i < n; ++i) {
    constraint(x[i], p.lb ? p.lb[i] : -kInfinity, p.ub ? p.ub[i] : kInfinity, 1.0, y_bounds[i]);
  }
  for (int i = 0; i < m; ++i) {
    constraint(A.row(i).dot(x), p.lbA[i], p.ubA[i], A.row(i).norm(), y_rows[i]);
  }
  return k;
}

CertificateCheck checkInfeasibilityCertificate(const QpView& p, const Eigen::VectorXd& z_bounds,
                                               const Eigen::VectorXd& z_rows, double tolerance) {
  Eigen::VectorXd work(p.n);
  return checkInfeasibilityCertificate(p, z_bounds, z_rows, tolerance, work);
}

CertificateCheck checkInfeasibilityCertificate(const QpView& p, const Eigen::VectorXd& z_bounds,
                                               const Eigen::VectorXd& z_rows, double tolerance,
                                               Eigen::VectorXd& work) {
  const int n = p.n;
  const int m = p.m;
  Eigen::Map<const RowMatrixXd> A(p.A, m, n);
  CertificateCheck c;
  auto lower = [&](int i) { return i < n ? (p.lb ? p.lb[i] : -kInfinity) : p.lbA[i - n]; };
  auto upper = [&](int i) { return i < n ? (p.ub ? p.ub[i] : kInfinity) : p.ubA[i - n]; };
  for (int i = 0; i < n + m; ++i) {
    if (lower(i) > upper(i)) {
      c.empty_interval = true;
      c.violation_bound = std::max(c.violation_bound, lower(i) - upper(i));
    }
  }
  if (c.empty_interval) {
    c.valid = true;
    return c;
  }
  auto r = work.head(n);
  r = z_bounds.head(n);
  if (m > 0) r.noalias() += A.transpose() * z_rows.head(m);
  const double zmax =
      std::max(z_bounds.lpNorm<Eigen::Infinity>(), m > 0 ? z_rows.lpNorm<Eigen::Infinity>() : 0.0);
  const double z1 = z_bounds.lpNorm<1>() + (m > 0 ? z_rows.lpNorm<1>() : 0.0);
  if (!(zmax > 0.0)) {
    c.residual = kInfinity;
    c.violation_bound = -kInfinity;
    return c;
  }
  const double amax = m > 0 ? A.cwiseAbs().maxCoeff() : 0.0;
  c.residual = r.lpNorm<Eigen::Infinity>() / (zmax * std::max(1.0, amax));
  double beta = 0.0;
  bool finite = true;
  for (int i = 0; i < n + m; ++i) {
    const double z = i < n ? z_bounds[i] : z_rows[i - n];
    if (z > 0.0) {
      finite &= upper(i) < kInfinity;
      beta += z * upper(i);
    } else if (z < 0.0) {
      finite &= lower(i) > -kInfinity;
      beta += z * lower(i);
    }
  }
  c.violation_bound = finite ? -beta / z1 : -kInfinity;
  c.valid = std::isfinite(c.residual) && c.residual <= 1e-8 && c.violation_bound > tolerance;
  return c;
}

}  // namespace hri::qp
