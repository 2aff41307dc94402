#include "sim/true_arm.hpp"

#include <algorithm>

#include "sim/closed_loop_sim.hpp"

namespace hri::sim {

void TrueArm::init(const hands::HandScenario* truth, const SimConfig& cfg) {
  motion_.reset();
  walks_along_ = false;
  if (truth == nullptr) return;
  const human::ShoulderPlacement shoulder =
      human::placeShoulder(*truth, -std::max(0.0, cfg.camera_warmup_s), cfg.duration_s, cfg.body);
  if (!shoulder.valid) return;
  motion_ = std::make_unique<human::HandDrivenArm>(*truth, shoulder, cfg.body);
  walks_along_ = shoulder.walks_along;
  observed_ = cfg.human == "arm";
  rng_.seed(cfg.seed * 2654435761u + 97u);  // the markers' own noise stream: the hand's unchanged
  noise_ = std::normal_distribution<double>(0.0, std::max(0.0, cfg.observation_noise_m));
}

Eigen::Vector3d TrueArm::noisy(const Eigen::Vector3d& p) {
  const double x = noise_(rng_), y = noise_(rng_), z = noise_(rng_);
  return p + Eigen::Vector3d(x, y, z);
}

void TrueArm::observe(const perception::HandMeasurement& frame, pipeline::PlanningPipeline& pipe) {
  if (!observed_ || !motion_) return;
  const bool seen = frame.detected && motion_->poseAt(frame.t, pose_);
  const human::ArmPose& a = pose_.arm[0];
  pipe.observeArm(frame.t, noisy(a.elbow), noisy(a.shoulder), seen);
}

}  // namespace hri::sim
