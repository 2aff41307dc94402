#include "planning/motion_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hri::planning {

const char* toString(PlanSource s) {
  switch (s) {
    case PlanSource::kOptimal:
      return "optimal";
    case PlanSource::kShiftedPrevious:
      return "shifted-previous";
    case PlanSource::kBraking:
      return "braking";
  }
  return "unknown";
}

MotionPlanner::MotionPlanner(const robot::RobotKinematics& kinematics,
                             const PlannerSettings& settings)
    : kin_(kinematics), s_(settings), N_(0), mpc_(settings.mpc, kinematics.vertexCount()) {
  N_ = mpc_.settings().horizon;
  s_.mpc = mpc_.settings();
  for (int k = 0; k < N_; ++k) {
    plane_solvers_.push_back(std::make_unique<SeparatingPlaneSolver>(
        2 * kHandPointsPerStep * (1 + kMaxLimbPoints), 2 * kin_.vertexCount(), s_.plane));
  }
  reset();
}

void MotionPlanner::reset() {
  has_previous_ = false;
  previous_braking_ = false;
  mpc_warm_ = false;
  for (auto& p : planes_) p.valid = false;
  for (auto& p : previous_planes_) p.valid = false;
}

void MotionPlanner::linearise(const PlanTrajectory& traj) {
  for (int k = 0; k <= N_; ++k) {
    LinearisationPoint& lp = lin_[k];
    lp.q = traj.q_k[k];
    lp.qd = traj.qd_k[k];
    kin_.computeVerticesAndJacobians(lp.q, lp.vertices, lp.jacobians);
    kin_.endEffectorJacobian(lp.q, lp.ee_jacobian);
  }
}

void MotionPlanner::solvePlanes(const HandForecast& hand, PlanCycleStats& stats) {
  stats.min_plane_margin = std::numeric_limits<double>::infinity();
  if (!hand.present) {
    for (int k = 0; k < N_; ++k) planes_[k].valid = false;
    return;
  }
  const int V = kin_.vertexCount();
  std::array<Eigen::Vector3d, 2 * kHandPointsPerStep*(1 + kMaxLimbPoints)> hand_pts;
  const int limbs = std::clamp(hand.limb_points, 0, kMaxLimbPoints);
  std::array<Eigen::Vector3d, 2 * robot::kMaxVertices> robot_pts;
  for (int k = 0; k < N_; ++k) {
    int h = 0;
    // The hand (and the limb points) at k and k+1: corners of the cube around each sphere.
    auto addCube = [&](const Eigen::Vector3d& c, double r) {
      for (int corner = 0; corner < 8; ++corner) {
        hand_pts[h++] =
            c + r * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      }
    };
    for (int s = 0; s < 2; ++s) {
      addCube(hand.center[k + s], hand.radius[k + s]);
      for (int l = 0; l < limbs; ++l)
        addCube(hand.limb_center[l][k + s], hand.limb_radius[l][k + s]);
    }
    int n = 0;
    for (int s = 0; s < 2; ++s) {
      for (int i = 0; i < V; ++i) robot_pts[n++] = lin_[k + s].vertices.position[i];
    }
    // Start from this step's plane of the previous iteration, or of the previous cycle (shifted).
    const SeparatingPlane guess = planes_[k].valid ? planes_[k] : previous_planes_[k];
    qp::QpStatus st =
        plane_solvers_[k]->solve(hand_pts.data(), h, robot_pts.data(), n, guess, planes_[k]);
    stats.plane_iterations += plane_solvers_[k]->lastIterations();
    // The norm band (aᵀaᵖ ≥ 1 − ε) lets a warm-started plane turn only so far per solve: after the
    // hand passed around the arm, or when the planes stopped being re-solved because the MPC was
    // infeasible from its first iteration, the warm plane can face the wrong way for good (the
    // MPC then stays infeasible with a resting arm and a hand far away: the HIL finding of
    // docs/hil.md). A plane that does not separate is re-solved from the centroid direction and
    // the better of the two is kept.
    if (guess.valid && !(planes_[k].valid && planes_[k].margin > 0.0)) {
      SeparatingPlane fresh;
      const qp::QpStatus st_fresh = plane_solvers_[k]->solve(hand_pts.data(), h, robot_pts.data(),
                                                             n, SeparatingPlane{}, fresh);
      stats.plane_iterations += plane_solvers_[k]->lastIterations();
      ++stats.plane_reseeds;
      if (fresh.valid && (!planes_[k].valid || fresh.margin > planes_[k].margin)) {
        planes_[k] = fresh;
        st = st_fresh;
      }
    }
    if (st != qp::QpStatus::kOptimal) ++stats.plane_failures;
    if (planes_[k].valid)
      stats.min_plane_margin = std::min(stats.min_plane_margin, planes_[k].margin);
  }
}

namespace {

// Smallest distance between a robot vertex moving p0 -> p1 and the hand moving c0 -> c1 over
// the same step, both linear in time: the distance of the origin from the relative segment.
double closestApproach(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& c0, const Eigen::Vector3d& c1) {
  const Eigen::Vector3d r0 = p0 - c0;
  const Eigen::Vector3d dr = (p1 - c1) - r0;
  const double len2 = dr.squaredNorm();
  const double tau = len2 > 0.0 ? std::clamp(-r0.dot(dr) / len2, 0.0, 1.0) : 0.0;
  return (r0 + tau * dr).norm();
}

// Distance from p to the segment [a, b].
double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// True if p comes within `keep` of a limb capsule (consecutive limb points) at step k.
bool nearLimbs(const HandForecast& f, int k, const Eigen::Vector3d& p, double keep) {
  const int limbs = std::clamp(f.limb_points, 0, kMaxLimbPoints);
  for (int l = 0; l < limbs; ++l) {
    const int m = l + 1 < limbs ? l + 1 : l;
    const double r = std::max(f.limb_radius[l][k], f.limb_radius[m][k]);
    if (segmentDistance(p, f.limb_center[l][k], f.limb_center[m][k]) < keep + r) return true;
  }
  return false;
}

}  // namespace

bool MotionPlanner::conflictsWithForecast(const PlanTrajectory& traj,
                                          const HandForecast& hand) const {
  if (!hand.present) return false;
  // Swept check over every step from now, not only at the knots: a hand at 1.5 m/s covers
  // 0.15 m in one step, more than the margins it would slip through between samples.
  robot::VertexSet v0, v1;
  kin_.computeVertices(traj.q_k[0], v0);
  for (int k = 0; k < traj.plan.steps && k < N_; ++k) {
    kin_.computeVertices(traj.q_k[k + 1], v1);
    const double hand_radius = std::max(hand.radius[k], hand.radius[k + 1]);
    for (int i = 0; i < v1.count; ++i) {
      const double keep = hand_radius + v1.radius[i] + mpc_.bounds().d_safe;
      if (closestApproach(v0.position[i], v1.position[i], hand.center[k], hand.center[k + 1]) <
          keep) {
        return true;
      }
      // The limbs at both knots of the step (not swept: they move less than the hand).
      const double keep_limb = v1.radius[i] + mpc_.bounds().d_safe;
      if (hand.limb_points > 0 && (nearLimbs(hand, k, v0.position[i], keep_limb) ||
                                   nearLimbs(hand, k + 1, v1.position[i], keep_limb))) {
        return true;
      }
    }
    v0 = v1;
  }
  return false;
}

namespace {

// Whole Δt steps in `elapsed` (rounded down, or to the nearest with round = 0.5), 0..max.
int wholeSteps(double elapsed, double dt, int max, double round) {
  const double steps = std::floor(elapsed / dt + round + 1e-6);
  return static_cast<int>(std::clamp(steps, 0.0, static_cast<double>(max)));
}

PlanTrajectory shiftedBySteps(const PlanTrajectory& plan, int steps) {
  PlanTrajectory out = plan;
  for (int i = 0; i < steps; ++i) out = shiftedByOneStep(out);
  return out;
}

}  // namespace

void MotionPlanner::fallBack(double t, const JointState& start, const HandForecast& hand,
                             PlanCycleStats& stats, PlanTrajectory& out) {
  const double dt = s_.mpc.dt;
  mpc_warm_ = false;
  // The previous plan from t on: one step on (the tick), or, at any start time, the whole steps
  // since its start, beginning `behind` before t. Its grid is then behind the forecast's by
  // `behind`: it is checked at both neighbouring alignments.
  double behind = 0.0;
  PlanTrajectory cont;
  if (has_previous_) {
    const int steps = s_.any_start_time ? wholeSteps(t - previous_t_, dt, N_, 0.0) : 1;
    cont = shiftedBySteps(previous_, steps);
    if (s_.any_start_time) behind = std::max(0.0, t - previous_t_ - steps * dt);
    if (behind < 1e-6) behind = 0.0;
  }
  // A stop in progress is continued, never restarted. A braking plan stops each joint at the end
  // of the Δt step it reaches rest in (-q̇/Δt once below qdd·Δt): remade from the arm's state every
  // frame (a third of Δt), it would take off only a third of the speed each time and the arm
  // would creep on towards the hand, never at rest (issue 12: seed 1000 of the frame campaign).
  // On the tick the continued stop is the new one, so only the per-frame trigger needs it.
  const bool stopping = s_.any_start_time && has_previous_ && previous_braking_;
  if (stopping) {
    out = cont;
    stats.source = PlanSource::kBraking;
    stats.started_before_s = behind;
  } else if (has_previous_ && !conflictsWithForecast(cont, hand) &&
             (behind == 0.0 || !conflictsWithForecast(shiftedByOneStep(cont), hand))) {
    out = cont;  // ends at rest: the previous plan did
    stats.source = PlanSource::kShiftedPrevious;
    stats.started_before_s = behind;
  } else {
    // No previous plan, or the hand is now predicted where the previous plan goes: stop on the
    // spot instead, at the deceleration the MPC may use (never beyond the arm's limits).
    const MpcBounds& b = mpc_.bounds();
    out = brakingTrajectory(start, b.qdd_brake.isZero() ? b.qdd_max : b.qdd_brake, dt, N_);
    stats.source = PlanSource::kBraking;
    behind = 0.0;  // the new stop starts at t
  }
  previous_ = out;
  previous_t_ = t - behind;
  previous_braking_ = stats.source == PlanSource::kBraking;
  has_previous_ = true;
}

PlanCycleStats MotionPlanner::plan(double t, const JointState& start, const TaskReference& task,
                                   const HandForecast& hand, PlanTrajectory& out) {
  PlanCycleStats stats;
  const double dt = s_.mpc.dt;
  // Reference over the horizon.
  input_.start = start;
  for (int k = 0; k <= N_; ++k) {
    const ReferenceSample r = task.evaluate(t + k * dt);
    input_.q_ref[k] = r.q;
    input_.qd_ref[k] = r.qd;
    if (k < N_) input_.u_ref[k] = r.qdd;
  }
  // Linearisation trajectory: the previous plan shifted to now, from the measured state.
  PlanTrajectory traj;
  // Whole steps from the previous plan's start to t: 1 on the tick; the nearest one otherwise.
  const int steps_on =
      s_.any_start_time && has_previous_ ? wholeSteps(t - previous_t_, dt, N_, 0.5) : 1;
  if (has_previous_) {
    traj = shiftedBySteps(previous_, steps_on);
  } else {
    for (int k = 0; k < N_; ++k) traj.plan.u[k].setZero();
  }
  traj.plan.steps = static_cast<std::uint8_t>(N_);
  traj.plan.dt_us = planStepUs(dt);
  traj.plan.q0 = start.q;
  traj.plan.qd0 = start.qd;
  traj.rebuild();
  for (int k = 0; k < N_; ++k) {  // planes of the last cycle, steps_on steps on
    previous_planes_[k] = planes_[std::min(k + steps_on, N_ - 1)];
    planes_[k].valid = false;
  }

  PlanTrajectory candidate;
  bool solved = false;
  for (int it = 0; it < s_.max_iterations; ++it) {
    ++stats.iterations;
    linearise(traj);  // "update robot parameters": vertices and Jacobians along qᵖ
    solvePlanes(hand, stats);
    input_.linearisation = lin_.data();
    input_.planes = planes_.data();
    const SafetyMpc::Warm warm = it > 0      ? SafetyMpc::Warm::kPrevious
                                 : mpc_warm_ ? SafetyMpc::Warm::kShifted
                                             : SafetyMpc::Warm::kCold;
    const MpcResult r = mpc_.solve(input_, warm, candidate);
    stats.qp_iterations += r.iterations;
    stats.mpc_status = r.status;
    stats.fixed_part_stop = r.fixed_part_row >= 0;
    stats.infeasible_certified = r.fixed_part_row >= 0 || r.certificate_checked;
    stats.avoidance_active = r.avoidance_rows_active;
    if (r.status != qp::QpStatus::kOptimal) {
      solved = false;
      break;
    }
    solved = true;
    double change = 0.0;
    for (int k = 0; k < N_; ++k) change += (candidate.plan.u[k] - traj.plan.u[k]).squaredNorm();
    traj = candidate;
    if (change < s_.convergence_tol) break;
  }
  if (!hand.present) stats.min_plane_margin = std::numeric_limits<double>::infinity();

  if (solved) {
    out = traj;
    stats.source = PlanSource::kOptimal;
    mpc_warm_ = true;
    previous_ = out;
    previous_t_ = t;
    previous_braking_ = false;
    has_previous_ = true;
  } else {
    fallBack(t, start, hand, stats, out);
  }
  return stats;
}

}  // namespace hri::planning
