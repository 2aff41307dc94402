#pragma once
// MotionPlanner: Algorithm 1 of the paper (CollisionFreeTrajectoryComputation). Each cycle it
// alternates the separating planes (one QP per horizon step, Eq. lp) and the safety MPC (Eq. qp),
// linearised around the previous trajectory, until the plan stops changing or an iteration cap. If
// the MPC has no solution it keeps the previous plan shifted by one step, which ends at rest by
// construction (passive motion safety); with no previous plan, or when the current forecast puts
// the hand within d_safe of that previous plan's path, it brakes at once (within the arm's limits).
// Everything is allocated in the constructor: plan() allocates nothing.
#include <array>
#include <memory>
#include <vector>

#include "planning/joint_trajectory.hpp"
#include "planning/safety_mpc.hpp"
#include "planning/separating_plane_solver.hpp"
#include "planning/task_reference.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::planning {

inline constexpr int kHandPointsPerStep = 8;  // corners of the cube around the hand's sphere

// The arm behind the hand (`hri sim --human arm`, docs/human.md): up to this many more spheres
// per step (fingertip end, wrist, elbow, shoulder), consecutive ones joined by capsules.
inline constexpr int kMaxLimbPoints = 4;

// The predicted hand for the horizon: centre and radius (hand radius + prediction uncertainty) at
// t + kΔt, k = 0..N. absent: no hand seen, no avoidance rows. With limb points the obstacle of
// step k is the convex hull of the hand sphere and the limb spheres (one separating plane per
// step keeps the robot from all of them: the MPC's rows stay the same in number).
struct HandForecast {
  bool present = false;
  std::array<Eigen::Vector3d, kMaxHorizon + 1> center{};
  std::array<double, kMaxHorizon + 1> radius{};
  int limb_points = 0;  // 0: the hand alone (the paper's planner)
  std::array<std::array<Eigen::Vector3d, kMaxHorizon + 1>, kMaxLimbPoints> limb_center{};
  std::array<std::array<double, kMaxHorizon + 1>, kMaxLimbPoints> limb_radius{};
};

struct PlannerSettings {
  MpcSettings mpc;
  PlaneSettings plane;
  int max_iterations = 3;         // Algorithm 1 cap
  double convergence_tol = 1e-4;  // ‖U − Uᵖ‖² (rad²/s⁴) to stop early
  // false: plans come one Δt apart (the paper's tick) and the fallback is the previous plan
  // shifted by one step. true (the per-frame trigger): a plan may start at any time t; the
  // fallback continues the previous plan from where it is at t, on its own grid
  // (PlanCycleStats::started_before_s), so the arm's motion does not change; a stop in progress
  // (kBraking) is continued the same way, never remade from the arm's state.
  bool any_start_time = false;
};

enum class PlanSource : std::uint8_t { kOptimal, kShiftedPrevious, kBraking };
const char* toString(PlanSource s);

struct PlanCycleStats {
  PlanSource source = PlanSource::kBraking;
  int iterations = 0;        // Algorithm 1 iterations
  int qp_iterations = 0;     // MPC active-set iterations, summed
  int plane_iterations = 0;  // plane QP iterations, summed
  int plane_failures = 0;
  int plane_reseeds = 0;          // warm planes that did not separate, re-solved from the centroids
  int avoidance_active = 0;       // avoidance rows active in the final MPC solution
  double min_plane_margin = 0.0;  // over the horizon, of the final planes (m)
  qp::QpStatus mpc_status = qp::QpStatus::kInvalidInput;
  // kInfeasible because the hand is within the margin of a part no joint moves (not solved), or
  // an infeasible solve whose certificate checks (MpcResult).
  bool fixed_part_stop = false;
  bool infeasible_certified = false;
  // A continued previous plan (any_start_time) began this long before t: play it from there.
  double started_before_s = 0.0;
};

class MotionPlanner {
 public:
  MotionPlanner(const robot::RobotKinematics& kinematics, const PlannerSettings& settings);

  void setBounds(const MpcBounds& bounds) { mpc_.setBounds(bounds); }
  const MpcBounds& bounds() const { return mpc_.bounds(); }
  const PlannerSettings& settings() const { return s_; }
  void reset();

  // One planning cycle from the measured state; reference sampled from `task` at t + kΔt.
  PlanCycleStats plan(double t, const JointState& start, const TaskReference& task,
                      const HandForecast& hand, PlanTrajectory& out);

  const SafetyMpc& mpc() const { return mpc_; }
  const std::array<SeparatingPlane, kMaxHorizon>& planes() const { return planes_; }

  // True if some robot vertex of `traj` comes within d_safe of the forecast hand sphere during
  // any step, both moving linearly from knot to knot (a swept check, not only at the knots). The
  // fallback uses it to choose between the previous plan and braking.
  bool conflictsWithForecast(const PlanTrajectory& traj, const HandForecast& hand) const;

 private:
  void linearise(const PlanTrajectory& traj);
  void solvePlanes(const HandForecast& hand, PlanCycleStats& stats);
  // The fallback: the previous plan from t on, or braking from `start`.
  void fallBack(double t, const JointState& start, const HandForecast& hand, PlanCycleStats& stats,
                PlanTrajectory& out);

  const robot::RobotKinematics& kin_;
  PlannerSettings s_;
  int N_;
  SafetyMpc mpc_;
  std::vector<std::unique_ptr<SeparatingPlaneSolver>> plane_solvers_;
  std::array<SeparatingPlane, kMaxHorizon> planes_{};
  std::array<SeparatingPlane, kMaxHorizon> previous_planes_{};  // last cycle's, for warm start
  std::array<LinearisationPoint, kMaxHorizon + 1> lin_{};
  PlanTrajectory previous_;
  double previous_t_ = 0.0;  // start time of previous_
  bool has_previous_ = false;
  bool previous_braking_ = false;  // previous_ is a stop (kBraking)
  bool mpc_warm_ = false;
  MpcInput input_;
};

}  // namespace hri::planning
