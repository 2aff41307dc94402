#include "sim/closed_loop_sim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>

#include "config/data_dir.hpp"
#include "perception/aruco_hand_detector.hpp"
#include "perception/synthetic_perception.hpp"
#include "planning/qp/qp_file.hpp"
#include "prediction/predictor_factory.hpp"
#include "robot/capsule_clearance.hpp"
#include "robot/panda.hpp"

namespace hri::sim {

using planning::JointState;
using planning::JointTrajectory;
using planning::JointVector;

void IdealArm::reset(const JointState& s) {
  plan_.steps = 0;  // no plan: sample() holds the state
  plan_.q[0] = s.q;
  plan_.qd[0] = s.qd;
  t_in_plan_ = 0.0;
}

void IdealArm::command(const JointTrajectory& plan) {
  plan_ = plan;
  t_in_plan_ = 0.0;
}

JointState IdealArm::advance(double dt) {
  t_in_plan_ += dt;
  return plan_.sample(t_in_plan_);
}

namespace {

const robot::RobotKinematics* pandaKinematics(std::string& error) {
  static robot::RobotKinematics kin;
  static std::string load_error;
  static const bool ok = [] {
    robot::RobotDescription d;
    return robot::panda::loadDescription(d, &load_error) && kin.init(d, &load_error);
  }();
  if (!ok) {
    error = "cannot load the Panda model: " + load_error;
    return nullptr;
  }
  return &kin;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

planning::HandForecast inflatedHandForecast(prediction::HandPredictor& predictor,
                                            const Eigen::Vector3d& last_obs, double hand_radius_m,
                                            double camera_period_s, double dt, int horizon,
                                            Eigen::Vector3d* scratch) {
  planning::HandForecast f;
  f.present = true;
  f.center[0] = last_obs;
  const bool ok = predictor.predict(dt, horizon, scratch);
  // The plan made now takes effect until the next one: the hand may move on for one camera
  // frame and one planning period before the robot reacts. Inflate by that at its speed.
  const double hand_speed = ok ? predictor.firstStepSpeed(last_obs, dt, scratch) : 0.0;
  const double reaction_margin = hand_speed * (camera_period_s + dt);
  f.radius[0] = hand_radius_m + reaction_margin;
  for (int k = 0; k < horizon; ++k) {
    f.center[k + 1] = ok ? scratch[k] : last_obs;
    f.radius[k + 1] = hand_radius_m + (ok ? predictor.uncertaintyRadius(k) + reaction_margin
                                          : std::min(2.0 * (k + 1) * dt, 0.4));
  }
  return f;
}

planning::MpcBounds mpcBoundsFor(const SimConfig& cfg, const robot::JointLimitVectors& lim) {
  const planning::BehaviourBounds bb =
      planning::boundsFor(cfg.behaviour, cfg.mapping, lim.velocity);
  planning::MpcBounds bounds;
  bounds.q_min = lim.lower.array() + 0.01;
  bounds.q_max = lim.upper.array() - 0.01;
  bounds.qd_max = bb.joint_velocity;
  bounds.qdd_max = cfg.acceleration_scale * lim.acceleration;
  bounds.qdd_brake = lim.acceleration;
  bounds.ee_speed_max = bb.ee_speed;
  bounds.d_safe = bb.d_safe;
  return bounds;
}

double referenceEeSpeed(const robot::RobotKinematics& kin, const planning::TaskConfig& task) {
  if (task.poses.size() < 2) return 0.0;
  planning::TaskReference ref;
  ref.init(task, 0.0, task.poses[0]);  // the first segment: poses[0] -> poses[1]
  robot::PositionJacobian Je;
  double peak = 0.0;
  const double T = ref.segmentDuration();
  for (int i = 0; i <= 400; ++i) {
    const planning::ReferenceSample r = ref.evaluate(T * i / 400.0);
    kin.endEffectorJacobian(r.q, Je);
    peak = std::max(peak, (Je * r.qd).norm());
  }
  return peak;
}

SimConfig defaultSimConfig() {
  SimConfig c;
  const auto& table = planning::activeBehaviours();
  if (const planning::Behaviour* b = table.find("B4")) c.behaviour = *b;
  c.mapping = table.mapping;
  // Pick on the robot's right, place on its left, both low over the table (docs/simulation.md).
  JointVector pick, place;
  pick << -0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  place << 0.7, 0.25, 0.0, -2.1, 0.0, 2.35, 0.785;
  c.task.poses = {pick, place};
  c.task.nominal_joint_speed = 1.2;
  return c;
}

SimReport runSimulation(const SimConfig& cfg, const std::string& scenario_name,
                        const std::vector<Eigen::Vector3d>* nominal_ee, double free_run_peak) {
  SimReport rep;
  rep.behaviour = cfg.behaviour.id;
  rep.vmax = cfg.behaviour.v_max;
  rep.dmax = cfg.behaviour.d_max;
  rep.scenario = scenario_name;
  rep.predictor = cfg.predictor;
  rep.seed = cfg.seed;
  rep.duration_s = cfg.duration_s;
  rep.free_run_ee_speed_mps = free_run_peak;
  const robot::RobotKinematics* kin = pandaKinematics(rep.error);
  if (kin == nullptr) return rep;
  if (cfg.task.poses.size() < 2) {
    rep.error = "the task needs at least two poses";
    return rep;
  }
  std::string why;
  if (!planning::validateBehaviour(cfg.behaviour, why)) {
    rep.error = "behaviour " + cfg.behaviour.id + ": " + why;
    return rep;
  }

  Workspace ws;
  ws.pick = kin->endEffector(cfg.task.poses[0]);
  ws.place = kin->endEffector(cfg.task.poses[1]);
  ws.middle = kin->endEffector(0.5 * (cfg.task.poses[0] + cfg.task.poses[1]));
  ScenarioOptions so;
  so.seed = cfg.seed;
  auto scenario = makeScenario(scenario_name, ws, so, rep.error);
  if (!scenario) return rep;

  // The model file carries the LSTM weights and every predictor's validated per-step error
  // bound (used to inflate the hand), so it is loaded whichever predictor runs.
  prediction::lstm::ModelFile model;
  {
    const std::string path =
        cfg.weights_path.empty() ? config::dataPath(config::kWeightsFile) : cfg.weights_path;
    const prediction::lstm::LoadResult lr = prediction::lstm::loadModelFile(path, &model);
    if (!lr.ok) {
      rep.error = lr.error;
      return rep;
    }
  }
  std::string perr;
  auto predictor = prediction::makePredictor(cfg.predictor, &model, &perr);
  if (!predictor) {
    rep.error = perr;
    return rep;
  }

  std::unique_ptr<perception::SyntheticPerception> camera;
  if (cfg.perception == "synthetic") {
    camera = std::make_unique<perception::SyntheticPerception>();
    const perception::Status st = camera->init(perception::SyntheticSceneConfig{},
                                               std::make_unique<perception::ArucoHandDetector>());
    if (!st.ok()) {
      rep.error = "synthetic perception: " + st.message();
      return rep;
    }
  } else if (cfg.perception != "ideal") {
    rep.error = "unknown perception '" + cfg.perception + "' (known: ideal, synthetic)";
    return rep;
  }

  planning::MotionPlanner planner(*kin, cfg.planner);
  const auto& lim = kin->limits();
  const planning::MpcBounds bounds = mpcBoundsFor(cfg, lim);
  planner.setBounds(bounds);
  rep.d_safe = bounds.d_safe;

  rep.nominal_ee_speed_mps = referenceEeSpeed(*kin, cfg.task);
  const int N = planner.settings().mpc.horizon;
  const double dt = planner.settings().mpc.dt;
  JointState state;
  state.q = cfg.task.poses[0];
  IdealArm arm;
  arm.reset(state);
  planning::TaskReference task;
  task.init(cfg.task, 0.0, state.q);
  predictor->reset();

  std::mt19937 rng(cfg.seed * 7919u + 17u);
  std::normal_distribution<double> noise(0.0, cfg.observation_noise_m);
  const double obs_period = 1.0 / cfg.camera_rate_hz;
  double next_obs = -std::max(0.0, cfg.camera_warmup_s);
  bool last_valid = false;
  Eigen::Vector3d last_obs = Eigen::Vector3d::Zero();

  const int cycles = static_cast<int>(std::round(cfg.duration_s / dt));
  const int substeps = std::max(1, static_cast<int>(std::round(dt / cfg.substep_s)));
  const double sub_dt = dt / substeps;
  std::vector<double> cycle_ms;
  cycle_ms.reserve(cycles);
  long iterations = 0, qp_iterations = 0;
  rep.min_distance_m = std::numeric_limits<double>::infinity();
  robot::CapsuleSet caps;
  robot::PositionJacobian Jee;
  std::array<Eigen::Vector3d, prediction::kMaxPredictionSteps> pred{};
  int global_step = 0;
  if (!cfg.dump_qp_dir.empty()) {
    std::error_code ec;  // an existing file of that name threw (uncaught) before
    std::filesystem::create_directories(cfg.dump_qp_dir, ec);
    if (ec || !std::filesystem::is_directory(cfg.dump_qp_dir)) {
      rep.error = "cannot create the QP dump folder '" + cfg.dump_qp_dir + "'" +
                  (ec ? ": " + ec.message() : std::string(" (a file of that name exists)"));
      return rep;
    }
  }

  for (int c = 0; c < cycles; ++c) {
    const double t = c * dt;
    // Perception: camera-rate observations up to now, noisy; no hand is reported as such.
    while (next_obs <= t + 1e-9) {
      Eigen::Vector3d p;
      bool present = scenario->position(next_obs, p);
      if (camera) {  // render the frame and detect: what the planner gets is what was detected
        perception::HandTrajectorySample sample;
        sample.t = next_obs;
        sample.position = p;
        sample.visible = present;
        perception::HandMeasurement m;
        const perception::Status st = camera->measure(sample, m);
        rep.frames += present;
        present = st.ok() && m.detected;
        rep.frames_detected += present;
        p = m.position;
      } else if (present) {
        ++rep.frames;
        ++rep.frames_detected;
        p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      }
      predictor->observe(next_obs, p, present);
      last_valid = present;
      if (present) last_obs = p;
      next_obs += obs_period;
    }
    const planning::HandForecast forecast =
        last_valid ? inflatedHandForecast(*predictor, last_obs, cfg.hand_radius_m, obs_period, dt,
                                          N, pred.data())
                   : planning::HandForecast{};
    task.update(t, state);
    planning::JointTrajectory plan;
    const auto t0 = std::chrono::steady_clock::now();
    const planning::PlanCycleStats st = planner.plan(t, state, task, forecast, plan);
    const auto t1 = std::chrono::steady_clock::now();
    cycle_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    iterations += st.iterations;
    qp_iterations += st.qp_iterations;
    ++rep.plans;
    if (!plan.endsAtRest(1e-6)) ++rep.plans_not_at_rest;
    if (st.source != planning::PlanSource::kOptimal) ++rep.infeasible_steps;
    if (std::getenv("HRI_DEBUG_PLANNER")) {
      std::fprintf(stderr,
                   "t=%.1f src=%s status=%s it=%d qp_it=%d active=%d margin=%.3f ms=%.2f hand=%d\n",
                   t, planning::toString(st.source), qp::toString(st.mpc_status), st.iterations,
                   st.qp_iterations, st.avoidance_active, st.min_plane_margin, cycle_ms.back(),
                   forecast.present ? 1 : 0);
    }
    const bool avoiding = st.avoidance_active > 0;
    rep.avoidance_cycles += avoiding;
    if (!cfg.dump_qp_dir.empty()) {
      const qp::QpView v = planner.mpc().lastProblem();
      qp::QpProblem p = qp::QpProblem::unconstrained(v.n, v.m);
      p.H = planner.mpc().hessian();
      p.g = Eigen::Map<const Eigen::VectorXd>(v.g, v.n);
      p.A = Eigen::Map<const qp::RowMatrixXd>(v.A, v.m, v.n);
      p.lbA = Eigen::Map<const Eigen::VectorXd>(v.lbA, v.m);
      p.ubA = Eigen::Map<const Eigen::VectorXd>(v.ubA, v.m);
      p.lb = Eigen::Map<const Eigen::VectorXd>(v.lb, v.n);
      p.ub = Eigen::Map<const Eigen::VectorXd>(v.ub, v.n);
      const std::string err = qp::writeQpFile(
          (std::filesystem::path(cfg.dump_qp_dir) / qp::qpFileName(c + 1)).string(), p);
      if (!err.empty()) {
        rep.error = err;
        return rep;
      }
    }
    arm.command(plan);

    for (int s = 0; s < substeps; ++s, ++global_step) {
      JointVector accel;
      state = arm.advance(sub_dt);
      plan.sample((s + 1) * sub_dt, &accel);
      const double ts = t + (s + 1) * sub_dt;
      const Eigen::Vector3d ee = kin->endEffector(state.q);
      kin->endEffectorJacobian(state.q, Jee);
      const double ee_speed = (Jee * state.qd).norm();
      Eigen::Vector3d hand = Eigen::Vector3d::Zero();
      const bool present = scenario->position(ts, hand);
      double clearance = std::numeric_limits<double>::quiet_NaN();
      const bool moving = state.qd.cwiseAbs().maxCoeff() > 1e-3;
      if (present) {
        kin->computeCapsules(state.q, caps);
        const robot::Clearance cl =
            robot::robotClearance(caps, robot::HandShape::sphere(hand, cfg.hand_radius_m));
        clearance = cl.distance;
        rep.min_distance_m = std::min(rep.min_distance_m, clearance);
        if (cl.inContact()) {
          if (moving) {
            ++rep.collisions_while_moving;
          } else {
            ++rep.contacts_at_rest;
          }
        }
      }
      const bool limit_violation =
          (state.q.array() < lim.lower.array() - 1e-6).any() ||
          (state.q.array() > lim.upper.array() + 1e-6).any() ||
          (state.qd.cwiseAbs().array() > lim.velocity.array() + 1e-6).any() ||
          (accel.cwiseAbs().array() > lim.acceleration.array() + 1e-6).any() ||
          !state.q.allFinite() || !state.qd.allFinite();
      rep.joint_limit_violations += limit_violation;
      if (avoiding) {
        rep.peak_ee_speed_during_avoidance_mps =
            std::max(rep.peak_ee_speed_during_avoidance_mps, ee_speed);
      }
      if (nominal_ee && !rep.first_deviation_distance_m &&
          global_step < static_cast<int>(nominal_ee->size()) &&
          (ee - (*nominal_ee)[global_step]).norm() > 0.01) {
        rep.first_deviation_distance_m =
            present ? clearance : std::numeric_limits<double>::quiet_NaN();
      }
      if (cfg.collect_log) {
        rep.log.push_back({ts, state.q, state.qd, ee, ee_speed, present, hand, clearance,
                           bounds.d_safe, avoiding});
      }
    }
  }
  rep.tasks_completed = task.movesCompleted();
  rep.task_time_s = task.meanMoveTime();
  rep.mpc_median_ms = percentile(cycle_ms, 0.5);
  rep.mpc_p99_ms = percentile(cycle_ms, 0.99);
  rep.mpc_max_ms = cycle_ms.empty() ? 0.0 : *std::max_element(cycle_ms.begin(), cycle_ms.end());
  rep.mpc_iterations_mean = cycles ? double(iterations) / cycles : 0.0;
  rep.qp_iterations_mean = cycles ? double(qp_iterations) / cycles : 0.0;
  return rep;
}

NominalRun runNominal(const SimConfig& config) {
  SimConfig c = config;
  c.collect_log = true;
  c.dump_qp_dir.clear();
  const SimReport r = runSimulation(c, "none");
  NominalRun n;
  for (const LogRow& row : r.log) {
    n.ee.push_back(row.ee);
    n.peak_speed = std::max(n.peak_speed, row.ee_speed);
  }
  return n;
}

SimReport runWithNominal(const SimConfig& config, const std::string& scenario) {
  const NominalRun n = runNominal(config);
  return runSimulation(config, scenario, &n.ee, n.peak_speed);
}

}  // namespace hri::sim
