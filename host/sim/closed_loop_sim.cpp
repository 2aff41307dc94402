#include "sim/closed_loop_sim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>

#include "arm/ideal_arm.hpp"
#include "hands/hand_input.hpp"
#include "human/human_motion.hpp"
#include "pipeline/percentile.hpp"
#include "pipeline/planning_pipeline.hpp"
#include "pipeline/safety_metrics.hpp"
#include "planning/qp/qp_file.hpp"
#include "plant/mujoco_plant.hpp"
#include "plant/plant_video.hpp"
#include "robot/panda.hpp"
#include "sim/true_arm.hpp"

namespace hri::sim {

using planning::JointState;
using planning::JointVector;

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

// The hand side of the run: the simulated camera on the scenario, or a recording; the truth the
// safety figures use must be known.
bool openHands(const SimConfig& cfg, const std::string& scenario, const robot::RobotKinematics& kin,
               hands::HandInput& in, std::string& error) {
  hands::HandInputConfig hc;
  hc.camera = cfg.camera;
  hc.calib = cfg.calib;
  hc.scenario = scenario;
  hc.perception = cfg.perception;
  hc.rate_hz = cfg.camera_rate_hz;
  hc.first_frame_t = -std::max(0.0, cfg.camera_warmup_s);
  hc.noise_m = cfg.observation_noise_m;
  hc.seed = cfg.seed;
  const hands::Workspace ws = hands::workspaceOf(kin, cfg.task.poses[0], cfg.task.poses[1]);
  if (!hands::openHandInput(hc, ws, in, error)) return false;
  if (!in.truth) {
    error = "hri sim measures against the hand's truth: --camera " + cfg.camera +
            " has none (a tum: recording needs groundtruth_hand.csv)";
    return false;
  }
  return true;
}

std::string dumpQp(const planning::MotionPlanner& planner, const std::string& dir, int index) {
  const qp::QpView v = planner.mpc().lastProblem();
  qp::QpProblem p = qp::QpProblem::unconstrained(v.n, v.m);
  p.H = planner.mpc().hessian();
  p.g = Eigen::Map<const Eigen::VectorXd>(v.g, v.n);
  p.A = Eigen::Map<const qp::RowMatrixXd>(v.A, v.m, v.n);
  p.lbA = Eigen::Map<const Eigen::VectorXd>(v.lbA, v.m);
  p.ubA = Eigen::Map<const Eigen::VectorXd>(v.ubA, v.m);
  p.lb = Eigen::Map<const Eigen::VectorXd>(v.lb, v.n);
  p.ub = Eigen::Map<const Eigen::VectorXd>(v.ub, v.n);
  return qp::writeQpFile((std::filesystem::path(dir) / qp::qpFileName(index)).string(), p);
}

// The arm between two plans, one substep at a time: safety figures against the true hand, the
// EE path for the comparison with the nominal run, and the log.
struct Substepper {
  const SimConfig& cfg;
  const robot::RobotKinematics& kin;
  const std::vector<Eigen::Vector3d>* nominal_ee;
  SimReport& rep;
  pipeline::SafetyMetrics safety;
  robot::PositionJacobian Jee;
  int global_step = 0;
  const plant::MujocoPlant* physics = nullptr;  // its own-motion flags, when the port is physics

  // accel: the acceleration in force when the port knows it (the ideal arm), else null.
  void step(double ts, const JointState& state, const JointVector* accel, bool avoiding) {
    const Eigen::Vector3d ee = kin.endEffector(state.q);
    kin.endEffectorJacobian(state.q, Jee);
    const double ee_speed = (Jee * state.qd).norm();
    pipeline::OwnMotion own;
    if (physics) own = {physics->planMoving(), physics->pushedByHuman()};
    const pipeline::SafetyMetrics::Sample s =
        safety.sample(ts, state.q, state.qd, accel, physics ? &own : nullptr);
    if (avoiding) {
      rep.peak_ee_speed_during_avoidance_mps =
          std::max(rep.peak_ee_speed_during_avoidance_mps, ee_speed);
    }
    if (nominal_ee && !rep.first_deviation_distance_m &&
        global_step < static_cast<int>(nominal_ee->size()) &&
        (ee - (*nominal_ee)[global_step]).norm() > 0.01) {
      rep.first_deviation_distance_m =
          s.hand_present ? s.clearance : std::numeric_limits<double>::quiet_NaN();
    }
    if (cfg.collect_log) {
      rep.log.push_back({ts, state.q, state.qd, ee, ee_speed, s.hand_present, s.hand, s.clearance,
                         rep.d_safe, avoiding});
    }
    ++global_step;
  }
  void finish() {
    const pipeline::SafetyFigures& f = safety.figures();
    rep.min_distance_m = f.min_clearance_m;
    rep.collisions_while_moving = f.collisions_while_moving;
    rep.contacts_at_rest = f.contacts_at_rest;
    rep.joint_limit_violations = f.limit_violations;
    rep.joint_limit_violations_pushed = f.limit_violations_pushed;
    rep.has_arm = f.has_arm;
    rep.parts = f.part;
    rep.arm_samples = f.samples_with_arm;
    rep.arm_samples_out_of_reach = f.arm_samples_out_of_reach;
  }
};

void debugCycle(double t, const planning::PlanCycleStats& st, double ms, bool hand) {
  std::fprintf(stderr,
               "t=%.1f src=%s status=%s it=%d qp_it=%d active=%d margin=%.3f ms=%.2f hand=%d\n", t,
               planning::toString(st.source), qp::toString(st.mpc_status), st.iterations,
               st.qp_iterations, st.avoidance_active, st.min_plane_margin, ms, hand ? 1 : 0);
}

// The arm is at rest below this joint speed (the host-kill figure).
constexpr double kRestSpeedRadS = 0.01;

// The arm port of cfg.plant; a physics plant also gets the person (the true arm, TrueArm).
struct ArmSide {
  std::unique_ptr<plant::HumanGeometry> human;
  std::unique_ptr<arm::ArmPort> port;
  plant::MujocoPlant* physics = nullptr;
  std::unique_ptr<plant::PlantVideo> video;
};
bool openArm(const SimConfig& cfg, const human::HumanMotion* person, ArmSide& arm,
             std::string& error) {
  if (cfg.plant == "ideal") {
    arm.port = std::make_unique<arm::IdealArm>();
    return true;
  }
  if (cfg.plant != "mujoco") {
    error = "unknown plant '" + cfg.plant + "' (ideal, mujoco)";
    return false;
  }
  if (cfg.trigger == pipeline::PlanTrigger::kFrame) {
    // A continued plan that started before now would need the physics to be there already.
    error = "--trigger frame runs on the ideal plant only (not yet with --plant mujoco)";
    return false;
  }
  if (person != nullptr) arm.human = std::make_unique<plant::UpperBodyHuman>(*person, 1);
  auto p = std::make_unique<plant::MujocoPlant>();
  plant::PlantConfig pc;
  pc.physics_dt_s = cfg.plant_physics_dt_s;
  pc.executor_rate_hz = cfg.executor_rate_hz;
  pc.acceleration_feedforward = cfg.drive_feedforward;
  if (!p->init(pc, arm.human.get(), error)) return false;
  if (!cfg.scene_path.empty() && !p->saveScene(cfg.scene_path, error)) return false;
  if (!cfg.video_path.empty()) {
    arm.video = std::make_unique<plant::PlantVideo>();
    if (!arm.video->open(cfg.video_path, plant::VideoConfig{}, error)) return false;
    p->attachVideo(arm.video.get());
  }
  arm.physics = p.get();
  arm.port = std::move(p);
  return true;
}

// The report's header: what is run.
SimReport reportHeader(const SimConfig& cfg, const std::string& scenario_name,
                       double free_run_peak) {
  SimReport rep;
  rep.behaviour = cfg.behaviour.id;
  rep.vmax = cfg.behaviour.v_max;
  rep.dmax = cfg.behaviour.d_max;
  rep.scenario = cfg.camera.empty() ? scenario_name : cfg.camera;
  rep.predictor = cfg.predictor;
  rep.seed = cfg.seed;
  rep.duration_s = cfg.duration_s;
  rep.free_run_ee_speed_mps = free_run_peak;
  return rep;
}

// One closed-loop run, step by step: open (the pipeline, the hand, the arm port), then planning
// cycles and arm substeps on the tick or per frame, then the figures.
struct SimRun {
  SimRun(const SimConfig& c, SimReport& r) : cfg(c), rep(r) {}
  const SimConfig& cfg;
  SimReport& rep;
  pipeline::PlanningPipeline pipe;
  hands::HandInput hand;
  hands::HandSource* camera = nullptr;
  double dt = 0.0;
  TrueArm true_arm;
  ArmSide arm;
  JointState state;
  // The host plans from the plan it sent, evaluated now (as the CAN host does from the
  // acknowledged plan); the measured state drives task progress and the safety figures. For the
  // ideal arm both are the same numbers.
  PlanTrajectory sent;
  bool have_sent = false;
  double t_in_sent = 0.0;
  planning::TaskReference task;
  int cycles = 0;
  int substeps = 0;
  double sub_dt = 0.0;
  std::vector<double> cycle_ms;
  long iterations = 0, qp_iterations = 0;
  std::optional<Substepper> sub;
  bool debug = false;
  perception::HandMeasurement frame;
  std::chrono::steady_clock::duration in_arm{};
  bool avoiding = false;

  // The kinematics, the pipeline, the hand, the arm port at the task's first pose and the QP
  // dump folder; false: rep.error says what is wrong.
  bool open(const std::string& scenario_name, const std::vector<Eigen::Vector3d>* nominal_ee) {
    const robot::RobotKinematics* kin = pandaKinematics(rep.error);
    if (kin == nullptr) return false;
    if (!pipe.init(cfg, *kin, rep.error)) return false;
    if (!openHands(cfg, scenario_name, *kin, hand, rep.error)) return false;
    camera = hand.source.get();
    rep.replay_gated_samples = hand.truth ? hand.truth->gatedSamples() : 0;
    rep.d_safe = pipe.bounds().d_safe;
    rep.nominal_ee_speed_mps = referenceEeSpeed(*kin, cfg.task);

    dt = pipe.dt();
    rep.plant = cfg.plant;
    rep.drive_feedforward = plant::toString(cfg.drive_feedforward);
    rep.human = cfg.human;
    if (!true_arm.init(hand.truth.get(), cfg, rep.error)) return false;
    rep.shoulder_walks = true_arm.walksAlong();
    rep.human_arm_source = true_arm.source();
    rep.arm_segment_gated_frames = true_arm.segmentGatedFrames();
    if (!openArm(cfg, true_arm.motion(), arm, rep.error)) return false;
    state.q = cfg.task.poses[0];
    if (!arm.port->reset(state, rep.error)) return false;
    task.init(cfg.task, 0.0, state.q);
    pipe.startRun();

    cycles = static_cast<int>(std::round(cfg.duration_s / dt));
    substeps = std::max(1, static_cast<int>(std::round(dt / cfg.substep_s)));
    sub_dt = dt / substeps;
    cycle_ms.reserve(cycles);
    sub.emplace(
        Substepper{cfg, *kin, nominal_ee, rep, {*kin, hand.truth.get(), cfg.hand_radius_m}, {}, 0});
    sub->physics = arm.physics;
    sub->safety.setArm(true_arm.motion());
    if (!cfg.dump_qp_dir.empty()) {
      std::error_code ec;  // an existing file of that name threw (uncaught) before
      std::filesystem::create_directories(cfg.dump_qp_dir, ec);
      if (ec || !std::filesystem::is_directory(cfg.dump_qp_dir)) {
        rep.error = "cannot create the QP dump folder '" + cfg.dump_qp_dir + "'" +
                    (ec ? ": " + ec.message() : std::string(" (a file of that name exists)"));
        return false;
      }
    }
    debug = std::getenv("HRI_DEBUG_PLANNER") != nullptr;
    return true;
  }

  void observe(const perception::HandMeasurement& f) {  // the hand, and the arm's markers
    pipe.observe(f);
    true_arm.observe(f, pipe);
  }

  // One planning cycle at t; "" or an error. A host killed at host_stops_at_s sends nothing
  // more: the executor plays the last plan out.
  std::string planAt(double t) {
    const planning::HandForecast forecast = pipe.forecast();
    state = arm.port->read(t);
    task.update(t, state);
    if (cfg.host_stops_at_s >= 0 && t >= cfg.host_stops_at_s) return {};
    const JointState start = have_sent ? planning::stateAt(sent, t_in_sent) : state;
    PlanTrajectory plan;
    const auto t0 = std::chrono::steady_clock::now();
    const planning::PlanCycleStats st = pipe.plan(t, start, task, forecast, plan);
    const auto t1 = std::chrono::steady_clock::now();
    recordCycle(t, st, std::chrono::duration<double, std::milli>(t1 - t0).count(), plan,
                forecast.present);
    send(t, st, plan);
    return cfg.dump_qp_dir.empty() ? std::string()
                                   : dumpQp(pipe.planner(), cfg.dump_qp_dir, rep.plans);
  }

  // The cycle's figures: MPC time and iterations, plans, fallbacks, avoidance.
  void recordCycle(double t, const planning::PlanCycleStats& st, double ms,
                   const PlanTrajectory& plan, bool hand_present) {
    cycle_ms.push_back(ms);
    iterations += st.iterations;
    qp_iterations += st.qp_iterations;
    ++rep.plans;
    if (!planning::endsAtRest(plan, 1e-6)) ++rep.plans_not_at_rest;
    if (st.source != planning::PlanSource::kOptimal) ++rep.infeasible_steps;
    rep.fixed_part_stops += st.fixed_part_stop;
    const bool solved_infeasible =
        st.mpc_status == qp::QpStatus::kInfeasible && !st.fixed_part_stop;
    rep.mpc_infeasible += solved_infeasible;
    rep.mpc_infeasible_certified += solved_infeasible && st.infeasible_certified;
    if (debug) debugCycle(t, st, cycle_ms.back(), hand_present);
    avoiding = st.avoidance_active > 0;
    rep.avoidance_cycles += avoiding;
  }

  // The plan to the arm port, played from where the arm is on it.
  void send(double t, const planning::PlanCycleStats& st, const PlanTrajectory& plan) {
    arm.port->write(plan, t);
    sent = plan;
    have_sent = true;
    // A continued previous plan (per-frame trigger) started earlier: the ideal arm is already
    // that far into it (the physics plant refuses this trigger, see openArm).
    t_in_sent = std::max(0.0, st.started_before_s);
    if (t_in_sent > 0.0) arm.port->update(t_in_sent);
    rep.last_plan_end_s = t - t_in_sent + sent.plan.durationUs() * 1e-6;
  }

  // The arm one substep on, to run time ts, and its figures.
  void substep(double ts) {
    const auto a0 = std::chrono::steady_clock::now();
    arm.port->update(sub_dt);
    in_arm += std::chrono::steady_clock::now() - a0;
    t_in_sent += sub_dt;  // summed as the ideal arm sums it: the same state to the last bit
    state = arm.port->read(ts);
    JointVector accel;
    planning::stateAt(sent, t_in_sent, &accel);
    sub->step(ts, state, arm.physics ? nullptr : &accel, avoiding);
    if (ts >= rep.last_plan_end_s - 1e-9) {
      const double speed = state.qd.cwiseAbs().maxCoeff();
      rep.max_speed_after_last_plan_end = std::max(rep.max_speed_after_last_plan_end, speed);
      if (speed >= 0.01) {
        rep.settle_after_last_plan_end_s = std::max(0.0, ts - rep.last_plan_end_s);
      }
    }
  }

  // The paper's trigger: a plan every Δt from every frame up to then; "" or an error.
  std::string onTheTick() {
    for (int c = 0; c < cycles; ++c) {
      const double t = c * dt;
      while (camera->poll(t, frame)) observe(frame);  // every frame up to now
      const std::string error = planAt(t);
      if (!error.empty()) return error;
      for (int s = 0; s < substeps; ++s) substep(t + (s + 1) * sub_dt);
    }
    return {};
  }

  // Per frame: plan at the first substep a new frame is seen at, or Δt after the last plan
  // when no frame came (a camera that stopped must not freeze the plan); "" or an error.
  std::string perFrame() {
    const long steps = std::lround(cfg.duration_s / sub_dt);
    double in_plan = 0.0;
    for (long i = 0; i < steps; ++i) {
      const double t = i * sub_dt;
      bool fresh = i == 0;
      while (camera->poll(t, frame)) {
        observe(frame);
        fresh = true;
      }
      if (fresh || in_plan >= dt - 1e-9) {
        const std::string error = planAt(t);
        if (!error.empty()) return error;
        in_plan = 0.0;
      }
      in_plan += sub_dt;
      substep(t + sub_dt);
    }
    return {};
  }

  // The run's figures into rep.
  void finish() {
    rep.arm_wall_time_s = std::chrono::duration<double>(in_arm).count();
    sub->finish();
    if (arm.physics != nullptr) {
      rep.plant_figures = arm.physics->figures();
      rep.iso_ts_15066_violations = rep.plant_figures->iso_ts_15066_violations;
    }
    if (arm.video) {
      arm.video->close();
      rep.video_frames = arm.video->frames();
      rep.video_error = arm.physics->videoError();
    }
    rep.frames = camera->framesWithHand();
    rep.frames_detected = camera->framesDetected();
    rep.tasks_completed = task.movesCompleted();
    rep.task_time_s = task.meanMoveTime();
    rep.mpc_median_ms = pipeline::percentile(cycle_ms, 0.5);
    rep.mpc_p99_ms = pipeline::percentile(cycle_ms, 0.99);
    rep.mpc_max_ms = cycle_ms.empty() ? 0.0 : *std::max_element(cycle_ms.begin(), cycle_ms.end());
    rep.mpc_iterations_mean = rep.plans ? double(iterations) / rep.plans : 0.0;
    rep.qp_iterations_mean = rep.plans ? double(qp_iterations) / rep.plans : 0.0;
  }
};

}  // namespace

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
  static_cast<pipeline::PipelineConfig&>(c) = pipeline::defaultPipelineConfig();
  return c;
}

SimReport runSimulation(const SimConfig& cfg, const std::string& scenario_name,
                        const std::vector<Eigen::Vector3d>* nominal_ee, double free_run_peak) {
  SimReport rep = reportHeader(cfg, scenario_name, free_run_peak);
  SimRun run(cfg, rep);
  if (!run.open(scenario_name, nominal_ee)) return rep;
  const auto run_t0 = std::chrono::steady_clock::now();
  rep.error = cfg.trigger == pipeline::PlanTrigger::kTick ? run.onTheTick() : run.perFrame();
  if (!rep.error.empty()) return rep;
  rep.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_t0).count();
  run.finish();
  return rep;
}

NominalRun runNominal(const SimConfig& config) {
  SimConfig c = config;
  c.collect_log = true;
  c.dump_qp_dir.clear();
  c.camera.clear();  // the nominal run has no hand
  c.video_path.clear();
  c.scene_path.clear();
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
