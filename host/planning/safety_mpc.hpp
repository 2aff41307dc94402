#pragma once
// SafetyMpc: Eq. (qp) of the paper. The condensed QP over U = (u_0 … u_{N-1}) for the joint double
// integrator with step Δt: tracking of the task reference (Q on q, q̇; R on q̈), acceleration
// bounds, position bounds (k = 1..N), velocity bounds (k = 1..N-1), the terminal rest q̇_N = 0
// (passive motion safety), end-effector speed rows (v_max), and the avoidance rows linearised
// around the previous trajectory qᵖ: aₖᵀrⁱ(qᵖ) + aₖᵀJⁱ(qᵖ)(q − qᵖ) ≥ bₖ + d_safe + ρⁱ, at q_k
// (k ≥ 1) and at q_{k+1}. All workspace is allocated in the constructor; solve() allocates nothing.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "planning/joint_trajectory.hpp"
#include "planning/qp/active_set_solver.hpp"
#include "planning/separating_plane_solver.hpp"
#include "robot/robot_types.hpp"

namespace hri::planning {

struct MpcSettings {
  int horizon = 10;  // N
  double dt = 0.1;   // s
  double weight_position = 100.0;
  double weight_velocity = 1.0;
  double weight_acceleration = 0.01;
};

struct MpcBounds {
  JointVector q_min = JointVector::Constant(-qp::kInfinity);
  JointVector q_max = JointVector::Constant(qp::kInfinity);
  JointVector qd_max = JointVector::Ones();   // symmetric
  JointVector qdd_max = JointVector::Ones();  // symmetric
  // Deceleration of the stop of last resort (no feasible plan, hand on the old path): the arm's
  // own limits, typically above qdd_max, which is kept lower for comfort. Zero: use qdd_max.
  JointVector qdd_brake = JointVector::Zero();
  double ee_speed_max = qp::kInfinity;  // m/s
  double d_safe = 0.0;                  // m
};

// The linearisation point at step k (k = 0..N): the previous trajectory's configuration with its
// robot vertices, their Jacobians and the end-effector Jacobian.
struct LinearisationPoint {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  robot::VertexSet vertices;
  robot::VertexJacobians jacobians;
  robot::PositionJacobian ee_jacobian = robot::PositionJacobian::Zero();
};

struct MpcInput {
  JointState start;
  std::array<JointVector, kMaxHorizon + 1> q_ref{};   // k = 1..N used
  std::array<JointVector, kMaxHorizon + 1> qd_ref{};  // k = 1..N used
  std::array<JointVector, kMaxHorizon> u_ref{};       // k = 0..N-1
  const LinearisationPoint* linearisation = nullptr;  // N+1 entries
  const SeparatingPlane* planes = nullptr;            // N entries (invalid: no avoidance at k)
};

struct MpcResult {
  qp::QpStatus status = qp::QpStatus::kInvalidInput;
  int iterations = 0;
  int active_constraints = 0;
  int avoidance_rows_active = 0;
  // >= 0: this avoidance row belongs to a vertex no joint moves (on the axis of joint 1) and asks
  // for clearance that vertex does not have: the hand is at a part of the robot that cannot move
  // away. The QP is infeasible by construction (the row is its own certificate); it is not solved
  // and the planner stops the arm (its fallback), as it would for any infeasible cycle.
  int fixed_part_row = -1;
  // After a solved kInfeasible: the solver's dual ray, checked (qp::checkInfeasibilityCertificate).
  bool certificate_checked = false;
  double certificate_residual = 0.0, certificate_violation = 0.0;
};

// The end-effector speed limit |J_ee q̇| ≤ v_max as linear rows: |dᵢᵀ J_ee q̇| ≤ v_max / r for the
// 13 directions here (axes, cube diagonals, face diagonals), r = kEePolytopeCircumradius the
// largest ratio of the polytope's circumradius to its inradius: an inner approximation of the ball.
inline constexpr int kEeSpeedDirections = 13;
inline constexpr double kEePolytopeCircumradius = 1.1285;
const std::array<Eigen::Vector3d, kEeSpeedDirections>& eeSpeedDirections();

class SafetyMpc {
 public:
  SafetyMpc(const MpcSettings& settings, int vertex_count);

  void setBounds(const MpcBounds& bounds) { bounds_ = bounds; }
  const MpcBounds& bounds() const { return bounds_; }
  const MpcSettings& settings() const { return s_; }
  int variables() const { return n_; }
  int rows() const { return m_; }

  enum class Warm { kCold, kPrevious, kShifted };
  // Builds the QP for `in` and solves it. On kOptimal `out` holds the plan (steps = N).
  MpcResult solve(const MpcInput& in, Warm warm, PlanTrajectory& out);

  // The QP of the last solve (for --dump-qp); its H is hessian() (n × n, constant).
  qp::QpView lastProblem() const;
  const Eigen::MatrixXd& hessian() const { return H_; }

 private:
  void buildConstantRows();
  void buildCycle(const MpcInput& in);
  void shiftActiveSet();
  int avoid1Row(int k, int i) const { return avoid1_ + (k - 1) * V_ + i; }  // k = 1..N-1
  int avoid2Row(int k, int i) const { return avoid2_ + k * V_ + i; }        // k = 0..N-1

  MpcSettings s_;
  MpcBounds bounds_;
  int N_, V_, n_, m_;
  int pos_, vel_, term_, ee_, avoid1_, avoid2_;  // first row of each block
  Eigen::MatrixXd Phi_q_, Phi_v_;                // (7N × 7N): q_k, q̇_k (k = 1..N) from U
  Eigen::MatrixXd H_;
  Eigen::VectorXd g_, lb_, ub_, lbA_, ubA_, cq_, cv_, ref_q_, ref_v_, ref_u_, work_;
  qp::RowMatrixXd A_;
  qp::ActiveSetSolver solver_;
  std::vector<qp::ActiveConstraint> shifted_;
  int shifted_count_ = 0;
  int fixed_part_row_ = -1;                     // see MpcResult::fixed_part_row
  Eigen::VectorXd z_bounds_, z_rows_, z_work_;  // infeasibility certificate, preallocated
};

}  // namespace hri::planning
