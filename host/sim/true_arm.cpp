#include "sim/true_arm.hpp"

#include <algorithm>

#include "human/recorded_arm.hpp"
#include "sim/closed_loop_sim.hpp"

namespace hri::sim {

bool TrueArm::init(const hands::HandScenario* truth, const SimConfig& cfg, std::string& error) {
  motion_.reset();
  source_.clear();
  segment_gated_ = 0;
  walks_along_ = false;
  if (truth == nullptr) return true;
  const auto* replay = dynamic_cast<const hands::ReplayHand*>(truth);
  const hands::HumanAssemblySource* ha = replay ? replay->humanAssemblySource() : nullptr;
  if (cfg.recorded_arm && ha != nullptr && ha->columns >= hands::kFullArmColumns) {
    auto recorded = std::make_unique<human::RecordedArm>();
    if (!recorded->load(*ha, cfg.body, error)) return false;
    segment_gated_ = recorded->segmentGatedFrames();
    motion_ = std::move(recorded);
    source_ = "recorded";
  } else {
    const human::ShoulderPlacement shoulder =
        human::placeShoulder(*truth, -std::max(0.0, cfg.camera_warmup_s), cfg.duration_s, cfg.body);
    if (!shoulder.valid) return true;
    motion_ = std::make_unique<human::HandDrivenArm>(*truth, shoulder, cfg.body);
    walks_along_ = shoulder.walks_along;
    source_ = "pose-model";
  }
  observed_ = cfg.human == "arm";
  rng_.seed(cfg.seed * 2654435761u + 97u);  // the markers' own noise stream: the hand's unchanged
  noise_ = std::normal_distribution<double>(0.0, std::max(0.0, cfg.observation_noise_m));
  return true;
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
