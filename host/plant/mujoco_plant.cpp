#include "plant/mujoco_plant.hpp"

#include "plant/panda_scene.hpp"
#include "plant/plant_video.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "config/data_dir.hpp"

namespace hri::plant {

namespace {

constexpr double kAbsentZ = -10.0;  // a part not in the scene is parked far below the floor

// The person's parts (robot geoms: contype 1 / conaffinity 2; human: 2 / 1, so only robot-human
// pairs collide): mocap bodies (kinematic), or free bodies with the effective mass of their
// ISO/TS 15066 region (yielding; MuJoCo gives them the inertia of their shape).
std::string humanBodiesXml(const HumanGeometry* human, bool kinematic) {
  std::ostringstream x;
  const int n = human ? human->partCount() : 0;
  for (int i = 0; i < n; ++i) {
    const HumanPartShape s = human->shape(i);
    x << "    <body name=\"human" << i << "_" << s.part << "\" pos=\"0 0 " << kAbsentZ << "\""
      << (kinematic ? " mocap=\"true\">\n" : ">\n      <freejoint/>\n")
      << "      <geom name=\"human" << i << "\" ";
    if (s.half_length > 0) {
      x << "type=\"capsule\" size=\"" << s.radius << " " << s.half_length << "\"";
    } else {
      x << "type=\"sphere\" size=\"" << s.radius << "\"";
    }
    if (!kinematic) x << " mass=\"" << safety::limitsOf(s.region).effective_mass_kg << "\"";
    x << " contype=\"2\" conaffinity=\"1\" rgba=\"0.95 0.7 0.55 0.7\"/>\n    </body>\n";
  }
  return x.str();
}

// Unit quaternion (w, x, y, z) turning +z onto the unit vector u.
void quatFromZ(const Eigen::Vector3d& u, double q[4]) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const double c = z.dot(u);
  if (c < -1 + 1e-12) {
    q[0] = 0, q[1] = 1, q[2] = 0, q[3] = 0;
    return;
  }
  const Eigen::Vector3d axis = z.cross(u);
  const double w = 1 + c;
  const double norm = std::sqrt(w * w + axis.squaredNorm());
  q[0] = w / norm, q[1] = axis.x() / norm, q[2] = axis.y() / norm, q[3] = axis.z() / norm;
}

}  // namespace

struct MujocoPlant::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  scene::ArmIndex arm;                               // joints, motors, moving links
  std::vector<int> geom_robot;                       // per geom: index in robot_bodies, or -1
  std::vector<int> geom_part;                        // per geom: human part index, or -1
  std::vector<int> part_mocap;                       // per part: mocap id (kinematic person)
  std::vector<int> part_body, part_qadr, part_dadr;  // per part: body, free joint (yielding)
  std::vector<HumanPartShape> parts;
  std::vector<Eigen::Vector3d> part_pos, part_vel;  // the scripted (target) pose's centre, speed
  std::vector<Eigen::Quaterniond> part_quat;
  std::vector<char> part_present;
  std::vector<double> jac;  // 3 x nv
  scene::FeedforwardScratch ff;
  // Velocities at the start of the physics step, before its contact forces act: the speeds "at
  // first touch" are the pre-impact ones (the step's own contact impulse is the person's push).
  std::vector<double> qvel_before;
  std::string scene_xml;  // what was loaded (saveScene)
  // Open contact events, one slot per (robot body, human part).
  std::vector<ContactEvent> open;
  std::vector<char> is_open, touched;
  std::vector<double> step_force;

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

MujocoPlant::MujocoPlant() : m_(std::make_unique<Impl>()) {}
MujocoPlant::~MujocoPlant() = default;

bool MujocoPlant::init(const PlantConfig& config, const HumanGeometry* human, std::string& error) {
  if (!(config.physics_dt_s > 0 && config.physics_dt_s <= 0.001)) {
    error = "physics timestep must be in (0, 1 ms]";
    return false;
  }
  if (!(config.executor_rate_hz >= 1 && config.executor_rate_hz <= 1000)) {
    error = "executor rate must be in [1, 1000] Hz";
    return false;
  }
  if (!(config.drive_bandwidth_rad_s > 0 && config.drive_bandwidth_rad_s <= 1000)) {
    error = "drive bandwidth must be in (0, 1000] rad/s";
    return false;
  }
  cfg_ = config;
  human_ = human;
  m_ = std::make_unique<Impl>();
  const std::string path =
      cfg_.model_path.empty() ? config::dataPath(config::kPandaMjcfFile) : cfg_.model_path;
  m_->m = scene::load(path, humanBodiesXml(human, cfg_.kinematic_human), cfg_.physics_dt_s,
                      m_->scene_xml, error);
  if (m_->m == nullptr) return false;
  mjModel* m = m_->m;
  m_->d = mj_makeData(m);
  dt_us_ = static_cast<std::uint64_t>(std::llround(cfg_.physics_dt_s * 1e6));
  exec_period_us_ = static_cast<std::uint64_t>(std::llround(1e6 / cfg_.executor_rate_hz));
  if (dt_us_ == 0 || std::fabs(dt_us_ * 1e-6 - cfg_.physics_dt_s) > 1e-12) {
    error = "physics timestep must be a whole number of microseconds";
    return false;
  }
  if (!scene::indexArm(m, path, m_->arm, error)) return false;
  const int nparts = human ? human->partCount() : 0;
  m_->geom_robot.assign(m->ngeom, -1);
  m_->geom_part.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const auto it =
        std::find(m_->arm.robot_bodies.begin(), m_->arm.robot_bodies.end(), m->geom_bodyid[g]);
    if (it != m_->arm.robot_bodies.end())
      m_->geom_robot[g] = int(it - m_->arm.robot_bodies.begin());
  }
  for (int i = 0; i < nparts; ++i) {
    m_->parts.push_back(human->shape(i));
    const int gid = mj_name2id(m, mjOBJ_GEOM, ("human" + std::to_string(i)).c_str());
    const int body = m->geom_bodyid[gid];
    m_->geom_part[gid] = i;
    m_->part_body.push_back(body);
    m_->part_mocap.push_back(m->body_mocapid[body]);
    const int jnt = m->body_jntnum[body] > 0 ? m->body_jntadr[body] : -1;
    m_->part_qadr.push_back(jnt >= 0 ? m->jnt_qposadr[jnt] : -1);
    m_->part_dadr.push_back(jnt >= 0 ? m->jnt_dofadr[jnt] : -1);
  }
  m_->part_pos.assign(nparts, Eigen::Vector3d(0, 0, kAbsentZ));
  m_->part_quat.assign(nparts, Eigen::Quaterniond::Identity());
  m_->part_present.assign(nparts, 0);
  m_->part_vel.assign(nparts, Eigen::Vector3d::Zero());
  m_->jac.assign(3 * m->nv, 0.0);
  m_->ff.init(m);
  m_->qvel_before.assign(m->nv, 0.0);
  const std::size_t slots = m_->arm.robot_bodies.size() * std::max(nparts, 1);
  m_->open.assign(slots, ContactEvent{});
  m_->is_open.assign(slots, 0);
  m_->touched.assign(slots, 0);
  m_->step_force.assign(slots, 0.0);
  if (!executor_.init(cfg_.executor)) {
    error = "the executor configuration is unusable";
    return false;
  }
  return true;
}

bool MujocoPlant::reset(const planning::JointState& s, std::string& error) {
  mjModel* m = m_->m;
  mjData* d = m_->d;
  if (m == nullptr) {
    error = "MujocoPlant::reset before a successful init";
    return false;
  }
  mj_resetData(m, d);
  for (int j = 0; j < kPlantJoints; ++j) {
    d->qpos[m_->arm.qadr[j]] = s.q[j];
    d->qvel[m_->arm.dadr[j]] = s.qd[j];
  }
  t_us_ = 0;
  next_exec_us_ = 0;
  next_plan_id_ = 1;
  fig_ = PlantFigures{};
  double moving_mass = 0;
  for (int b : m_->arm.robot_bodies) moving_mass += m->body_mass[b];
  fig_.robot_effective_mass_kg = safety::robotEffectiveMass(moving_mass, 0.0);
  std::fill(m_->is_open.begin(), m_->is_open.end(), 0);
  reference_valid_ = false;
  reference_qd_.setZero();
  touched_ever_ = false;
  last_touch_us_ = 0;
  qd_command_.setZero();
  qdd_command_.setZero();
  tau_.setZero();
  executor_.init(cfg_.executor);
  std::fill(m_->part_present.begin(), m_->part_present.end(), 0);  // placed where scripted
  poseHuman(0.0);
  std::fill(m_->part_vel.begin(), m_->part_vel.end(), Eigen::Vector3d::Zero());
  mj_forward(m, d);
  scene::tuneDrives(m, d, m_->arm, cfg_.drive_bandwidth_rad_s, tuned_inertia_, drives_);
  return true;
}

planning::JointState MujocoPlant::read(double /*t*/) {
  planning::JointState s;
  for (int j = 0; j < kPlantJoints; ++j) {
    s.q[j] = m_->d->qpos[m_->arm.qadr[j]];
    s.qd[j] = m_->d->qvel[m_->arm.dadr[j]];
  }
  return s;
}

void MujocoPlant::write(const PlanTrajectory& plan, double t) {
  JointPlan p = plan.plan;
  p.id = next_plan_id_++;
  p.start_time_us = static_cast<std::uint64_t>(std::llround(std::max(t, 0.0) * 1e6));
  const planning::JointState s = read(t);
  if (executor_.submitPlan(p, t_us_, s.q, s.qd) != firmware::PlanVerdict::kAccepted) {
    ++fig_.plans_rejected;
  }
}

void MujocoPlant::update(double dt) {
  const auto steps = static_cast<long>(std::llround(dt * 1e6 / double(dt_us_)));
  for (long i = 0; i < steps; ++i) {
    physicsStep();
    if (video_ != nullptr && !video_->capture(m_->m, m_->d, time(), video_error_)) video_ = nullptr;
  }
}

bool MujocoPlant::saveScene(const std::string& path, std::string& error) const {
  std::ofstream out(path);
  if (!m_ || !(out << m_->scene_xml) || !out.flush()) {
    error = "cannot write the scene '" + path + "'";
    return false;
  }
  return true;
}

void MujocoPlant::physicsStep() {
  mjModel* m = m_->m;
  mjData* d = m_->d;
  const planning::JointState s = read(time());
  if (t_us_ >= next_exec_us_) {
    firmware::ExecutorInput in;
    in.now_us = t_us_;
    in.q_measured = s.q;
    in.qd_measured = s.qd;
    firmware::ExecutorOutput out;
    executor_.process(in, out);
    // The command's slope over the executor period (what a drive's acceleration feed-forward
    // sees; the executor's law makes it the plan's acceleration while tracking).
    qdd_command_ = (out.qd_command - qd_command_) * (1e6 / double(exec_period_us_));
    if (!qdd_command_.allFinite()) qdd_command_.setZero();
    qd_command_ = out.qd_command;
    reference_valid_ = out.mode == firmware::ExecutorMode::kTracking ||
                       out.mode == firmware::ExecutorMode::kHolding;
    reference_qd_ = reference_valid_ ? out.reference.qd : JointVector::Zero();
    if (reference_valid_) {
      fig_.max_tracking_error_rad =
          std::max(fig_.max_tracking_error_rad, (s.q - out.reference.q).cwiseAbs().maxCoeff());
    }
    next_exec_us_ += exec_period_us_;
  }
  poseHuman(time());
  mj_step1(m, d);  // kinematics, contacts, bias forces at this instant
  const JointVector tau_ff =
      scene::feedforwardTorque(m, d, m_->arm, cfg_.gravity_feedforward,
                               cfg_.acceleration_feedforward, tuned_inertia_, qdd_command_, m_->ff);
  bool any_saturated = false;
  for (int j = 0; j < kPlantJoints; ++j) {
    bool sat = false;
    tau_[j] = drives_[j].step(qd_command_[j], s.qd[j], tau_ff[j], cfg_.physics_dt_s, &sat);
    any_saturated |= sat;
    d->ctrl[m_->arm.act[j]] = tau_[j];
  }
  fig_.torque_saturated_steps += any_saturated;
  driveHuman();
  std::copy(d->qvel, d->qvel + m->nv, m_->qvel_before.begin());
  mj_step2(m, d);
  recordContacts();
  t_us_ += dt_us_;
  ++fig_.physics_steps;
}

void MujocoPlant::poseHuman(double t) {
  mjData* d = m_->d;
  const double dt = cfg_.physics_dt_s;
  for (std::size_t i = 0; i < m_->parts.size(); ++i) {
    Eigen::Vector3d a, b;
    Eigen::Vector3d centre(0, 0, kAbsentZ);
    double q[4] = {1, 0, 0, 0};
    const bool present = human_->pose(t, int(i), a, b);
    if (present) {
      centre = 0.5 * (a + b);
      if ((b - a).norm() > 1e-9) quatFromZ((b - a).normalized(), q);
    }
    m_->part_vel[i] = (centre - m_->part_pos[i]) / dt;
    if (present != bool(m_->part_present[i])) m_->part_vel[i].setZero();
    m_->part_pos[i] = centre;
    m_->part_quat[i] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    const int mc = m_->part_mocap[i];
    if (mc >= 0) {  // kinematic: the body is where the script says
      for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mc + k] = centre[k];
      for (int k = 0; k < 4; ++k) d->mocap_quat[4 * mc + k] = q[k];
    } else if (!present || !m_->part_present[i]) {
      // Yielding, entering the scene (or parked): placed on its pose, moving as the script does
      // from there (a person walks in moving; a part at rest would lag its script at first).
      Eigen::Vector3d a1, b1;
      if (present && human_->pose(t + dt, int(i), a1, b1)) {
        m_->part_vel[i] = (0.5 * (a1 + b1) - centre) / dt;
      }
      const int qa = m_->part_qadr[i], da = m_->part_dadr[i];
      for (int k = 0; k < 3; ++k) d->qpos[qa + k] = centre[k];
      for (int k = 0; k < 4; ++k) d->qpos[qa + 3 + k] = q[k];
      for (int k = 0; k < 6; ++k) d->qvel[da + k] = k < 3 ? m_->part_vel[i][k] : 0.0;
    }
    m_->part_present[i] = present;
  }
}

void MujocoPlant::driveHuman() {
  const mjModel* m = m_->m;
  mjData* d = m_->d;
  for (std::size_t i = 0; i < m_->parts.size(); ++i) {
    const int body = m_->part_body[i];
    if (m_->part_mocap[i] >= 0) continue;
    mjtNum* w = d->xfrc_applied + 6 * body;
    const double mass = m->body_mass[body];
    for (int k = 0; k < 3; ++k) w[k] = -mass * m->opt.gravity[k], w[3 + k] = 0;  // its weight held
    if (!m_->part_present[i]) continue;
    const int da = m_->part_dadr[i];
    const Eigen::Vector3d x(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    const Eigen::Vector3d v(d->qvel[da], d->qvel[da + 1], d->qvel[da + 2]);
    const Eigen::Quaterniond q(d->xquat[4 * body], d->xquat[4 * body + 1], d->xquat[4 * body + 2],
                               d->xquat[4 * body + 3]);
    // A free joint's angular velocity is in the body frame.
    const Eigen::Vector3d w_world =
        q * Eigen::Vector3d(d->qvel[da + 3], d->qvel[da + 4], d->qvel[da + 5]);
    const double inertia = std::max(
        {m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]});
    const HumanPartShape& s = m_->parts[i];
    const BodyWrench f =
        trackingWrench(cfg_.human, mass, inertia, s.half_length + s.radius, x, v, q, w_world,
                       m_->part_pos[i], m_->part_vel[i], m_->part_quat[i]);
    for (int k = 0; k < 3; ++k) w[k] += f.force[k], w[3 + k] = f.torque[k];
    fig_.max_human_offset_m = std::max(fig_.max_human_offset_m, (x - m_->part_pos[i]).norm());
  }
}

void MujocoPlant::recordContacts() {
  const mjModel* m = m_->m;
  mjData* d = m_->d;
  const int nparts = static_cast<int>(m_->parts.size());
  if (nparts == 0) return;
  std::fill(m_->touched.begin(), m_->touched.end(), 0);
  std::fill(m_->step_force.begin(), m_->step_force.end(), 0.0);
  const double t = time();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int robot = m_->geom_robot[c.geom1], part = m_->geom_part[c.geom2];
    double sign = 1;  // +1: geom1 is the robot
    if (robot < 0 || part < 0) {
      robot = m_->geom_robot[c.geom2];
      part = m_->geom_part[c.geom1];
      sign = -1;
    }
    if (robot < 0 || part < 0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    const int slot = robot * nparts + part;
    m_->step_force[slot] += std::fabs(f[0]);
    // The robot's material point at the contact, and the person's part there.
    mj_jac(m, d, m_->jac.data(), nullptr, c.pos, m_->arm.robot_bodies[robot]);
    Eigen::Vector3d v_robot = Eigen::Vector3d::Zero();         // after the step (the event's max)
    Eigen::Vector3d v_robot_before = Eigen::Vector3d::Zero();  // before its contact force
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < m->nv; ++k) {
        v_robot[r] += m_->jac[r * m->nv + k] * d->qvel[k];
        v_robot_before[r] += m_->jac[r * m->nv + k] * m_->qvel_before[k];
      }
    }
    Eigen::Vector3d v_plan = Eigen::Vector3d::Zero();  // the same point moved by the plan's qd
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < kPlantJoints; ++j) {
        v_plan[r] += m_->jac[r * m->nv + m_->arm.dadr[j]] * reference_qd_[j];
      }
    }
    const Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);  // from geom1 to geom2
    Eigen::Vector3d v_human = m_->part_vel[part];                 // kinematic: the script's speed
    if (m_->part_mocap[part] < 0) {  // yielding: the body's point at the contact
      mj_jac(m, d, m_->jac.data(), nullptr, c.pos, m_->part_body[part]);
      v_human.setZero();
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < m->nv; ++k) v_human[r] += m_->jac[r * m->nv + k] * m_->qvel_before[k];
      }
    }
    const double closing = sign * (v_robot_before - v_human).dot(n);
    const double robot_closing = sign * v_robot_before.dot(n);
    const double speed = v_robot.norm();
    ContactEvent& e = m_->open[slot];
    if (!m_->is_open[slot]) {
      m_->is_open[slot] = 1;
      e = ContactEvent{};
      e.t_start_s = t;
      e.robot_link = mj_id2name(m, mjOBJ_BODY, m_->arm.robot_bodies[robot]);
      e.human_part = m_->parts[part].part;
      e.region = m_->parts[part].region;
      e.normal_speed_at_touch_mps = closing;
      e.robot_normal_speed_at_touch_mps = robot_closing;
      e.robot_speed_at_touch_mps = v_robot_before.norm();
      e.commanded_speed_at_touch_mps = v_plan.norm();
      e.moving = e.commanded_speed_at_touch_mps > kMovingContactSpeedMps ||
                 (e.robot_speed_at_touch_mps > kMovingContactSpeedMps && !touchedRecently());
    }
    e.t_end_s = t;
    e.max_robot_speed_mps = std::max(e.max_robot_speed_mps, speed);
    m_->touched[slot] = 1;
  }
  for (std::size_t slot = 0; slot < m_->open.size(); ++slot) {
    if (!m_->is_open[slot]) continue;
    if (m_->touched[slot]) {
      touched_ever_ = true;
      last_touch_us_ = t_us_;
      ContactEvent& e = m_->open[slot];
      const double fn = m_->step_force[slot];
      e.peak_normal_force_n = std::max(e.peak_normal_force_n, fn);
      double& window =
          t - e.t_start_s <= safety::kTransientWindowS ? e.transient_force_n : e.clamping_force_n;
      window = std::max(window, fn);
      e.impulse_ns += m_->step_force[slot] * cfg_.physics_dt_s;
    } else {
      closeContact(static_cast<int>(slot));
    }
  }
}

void MujocoPlant::closeContact(int slot) {
  ContactEvent& e = m_->open[slot];
  // Judged with the robot's own approach speed: the person's speed is not the robot's to limit.
  safety::Contact c;
  c.region = e.region;
  c.peak_force_n = e.transient_force_n;
  c.clamping_force_n = e.clamping_force_n;
  c.relative_speed_mps = std::max(0.0, e.robot_normal_speed_at_touch_mps);
  c.robot_effective_mass_kg = fig_.robot_effective_mass_kg;
  e.iso = safety::judge(c);
  // Power and force limiting judges the robot's motion: a person moving into a robot at rest
  // is recorded (force, verdict) but is not a PFL violation.
  if (e.moving) {
    ++fig_.contacts_while_moving;
    fig_.contacts_while_plan_moving += e.commanded_speed_at_touch_mps > kMovingContactSpeedMps;
    fig_.iso_ts_15066_violations += !e.iso.ok();
    fig_.max_contact_force_while_moving_n =
        std::max(fig_.max_contact_force_while_moving_n, e.peak_normal_force_n);
  } else {
    ++fig_.contacts_at_rest;
    fig_.iso_exceedances_at_rest += !e.iso.ok();
  }
  fig_.contacts.push_back(e);
  fig_.max_contact_force_n = std::max(fig_.max_contact_force_n, e.peak_normal_force_n);
  m_->is_open[slot] = 0;
}

const PlantFigures& MujocoPlant::figures() {
  for (std::size_t slot = 0; slot < m_->is_open.size(); ++slot) {
    if (m_->is_open[slot]) closeContact(static_cast<int>(slot));
  }
  return fig_;
}

bool MujocoPlant::planMoving() const {
  return reference_qd_.cwiseAbs().maxCoeff() > 1e-3;
}

bool MujocoPlant::touchedRecently() const {
  const auto memory_us = static_cast<std::uint64_t>(std::llround(kPushMemoryS * 1e6));
  return touched_ever_ && t_us_ - last_touch_us_ <= memory_us;
}

bool MujocoPlant::pushedByHuman() const {
  return !planMoving() && touchedRecently();
}

double MujocoPlant::bodyMass(const std::string& body) const {
  const int id = mj_name2id(m_->m, mjOBJ_BODY, body.c_str());
  return id < 0 ? -1.0 : m_->m->body_mass[id];
}

Eigen::Vector3d MujocoPlant::tcpPosition() const {
  const int id = mj_name2id(m_->m, mjOBJ_SITE, "tcp");
  if (id < 0) return Eigen::Vector3d::Constant(std::nan(""));
  const mjtNum* p = m_->d->site_xpos + 3 * id;
  return {p[0], p[1], p[2]};
}

double MujocoPlant::torqueLimit(int joint) const {
  return m_->m->actuator_ctrlrange[2 * m_->arm.act[joint] + 1];
}

}  // namespace hri::plant
