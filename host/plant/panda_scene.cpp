#include "plant/panda_scene.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "config/data_dir.hpp"

namespace hri::plant::scene {

namespace {
constexpr const char* kHumanMarker = "<!-- hri:human -->";
constexpr const char* kSceneName = "hri_panda_scene.xml";
}  // namespace

mjModel* load(const std::string& model_path, const std::string& bodies_xml, double dt_s,
              std::string& scene_xml, std::string& error) {
  const std::string path =
      model_path.empty() ? config::dataPath(config::kPandaMjcfFile) : model_path;
  std::ifstream in(path);
  if (!in) {
    error = "cannot read the MuJoCo model '" + path + "'";
    return nullptr;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  std::string xml = buf.str();
  const std::size_t at = xml.find(kHumanMarker);
  if (at == std::string::npos) {
    error = path + ": no '" + kHumanMarker + "' marker in the worldbody";
    return nullptr;
  }
  xml.replace(at, std::strlen(kHumanMarker), bodies_xml);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kSceneName, static_cast<int>(xml.size())) != 0) {
    error = "cannot place the scene in MuJoCo's virtual file system";
    return nullptr;
  }
  const int f = mj_findFileVFS(vfs.get(), kSceneName);
  std::memcpy(vfs->filedata[f], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(kSceneName, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) {
    error = path + ": " + err;
    return nullptr;
  }
  m->opt.timestep = dt_s;
  scene_xml = std::move(xml);
  return m;
}

bool indexArm(const mjModel* m, const std::string& what, ArmIndex& arm, std::string& error) {
  arm = ArmIndex{};
  for (int j = 0; j < kJoints; ++j) {
    const std::string jn = "panda_joint" + std::to_string(j + 1);
    const std::string an = "panda_motor" + std::to_string(j + 1);
    const int jid = mj_name2id(m, mjOBJ_JOINT, jn.c_str());
    const int aid = mj_name2id(m, mjOBJ_ACTUATOR, an.c_str());
    if (jid < 0 || aid < 0) {
      error = what + ": no joint '" + jn + "' or motor '" + an + "'";
      return false;
    }
    arm.qadr[j] = m->jnt_qposadr[jid];
    arm.dadr[j] = m->jnt_dofadr[jid];
    arm.act[j] = aid;
    arm.robot_bodies.push_back(m->jnt_bodyid[jid]);
  }
  const int hand = mj_name2id(m, mjOBJ_BODY, "panda_hand");
  if (hand >= 0) arm.robot_bodies.push_back(hand);
  return true;
}

void tuneDrives(const mjModel* m, const mjData* d, const ArmIndex& arm, double bandwidth_rad_s,
                JointVector& tuned_inertia, std::array<DriveVelocityLoop, kJoints>& drives) {
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m, M.data(), d->qM);
  const double w = bandwidth_rad_s;
  for (int j = 0; j < kJoints; ++j) {
    const int k = arm.dadr[j];
    tuned_inertia[j] = M[k * m->nv + k];
    const double kp = tuned_inertia[j] * w;
    drives[j].init({kp, kp * w / 4.0, m->actuator_ctrlrange[2 * arm.act[j] + 1]});
  }
}

void FeedforwardScratch::init(const mjModel* m) {
  jac.assign(3 * m->nv, 0.0);
  accel.assign(m->nv, 0.0);
  torque.assign(m->nv, 0.0);
}

JointVector feedforwardTorque(const mjModel* m, mjData* d, const ArmIndex& arm, bool gravity,
                              DriveFeedforward acceleration, const JointVector& tuned_inertia,
                              const JointVector& qdd, FeedforwardScratch& s) {
  JointVector tau = JointVector::Zero();
  if (gravity) {
    // Gravity compensation: -sum_b J_com,b^T m_b g over the robot's moving bodies.
    const int nv = m->nv;
    for (const int b : arm.robot_bodies) {  // other bodies (the person) have no robot dofs
      mj_jacBodyCom(m, d, s.jac.data(), nullptr, b);
      for (int j = 0; j < kJoints; ++j) {
        const int k = arm.dadr[j];
        double t = 0;
        for (int r = 0; r < 3; ++r) t -= s.jac[r * nv + k] * m->opt.gravity[r];
        tau[j] += t * m->body_mass[b];
      }
    }
  }
  if (acceleration == DriveFeedforward::kCommand) {
    tau += tuned_inertia.cwiseProduct(qdd);
  } else if (acceleration == DriveFeedforward::kModel) {
    std::fill(s.accel.begin(), s.accel.end(), 0.0);
    for (int j = 0; j < kJoints; ++j) s.accel[arm.dadr[j]] = qdd[j];
    mj_mulM(m, d, s.torque.data(), s.accel.data());  // M(q) at this step (mj_step1)
    for (int j = 0; j < kJoints; ++j) tau[j] += s.torque[arm.dadr[j]];
  }
  return tau;
}

}  // namespace hri::plant::scene
