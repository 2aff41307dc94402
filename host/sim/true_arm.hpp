#pragma once
// The person behind the simulated hand: for a human-assembly replay with every keypoint (18
// columns) the recorded right arm (human::RecordedArm: its wrist is the replayed hand); otherwise
// one arm of the pose model (human/) whose hand follows the true hand, its shoulder placed for
// this hand path (human::placeShoulder, docs/human.md). The
// physics plant moves this arm, the safety metrics measure against it whatever the planner
// avoids, and with --human arm ideal elbow and shoulder markers are seen in every frame in which
// the hand is detected (the true keypoints plus the hand's observation noise).
#include <memory>
#include <random>
#include <string>

#include "hands/hand_scenario.hpp"
#include "human/human_motion.hpp"
#include "perception/hand_measurement.hpp"
#include "pipeline/planning_pipeline.hpp"

namespace hri::sim {

struct SimConfig;

class TrueArm {
 public:
  // `truth` may be null (no hand truth: no arm); it must outlive this object. The arm is observed
  // only when cfg.human == "arm".
  // false + error: a full-arm recording that cannot be replayed as an arm.
  bool init(const hands::HandScenario* truth, const SimConfig& cfg, std::string& error);
  // The arm's motion (null: the hand is never in the scene, or no truth).
  const human::HumanMotion* motion() const { return motion_.get(); }
  bool walksAlong() const { return walks_along_; }
  // "recorded" (human::RecordedArm) or "pose-model" (human::HandDrivenArm); "" without an arm.
  const std::string& source() const { return source_; }
  // Recorded arms: frames whose elbow and shoulder were dropped for implausible segment lengths.
  std::size_t segmentGatedFrames() const { return segment_gated_; }
  // After pipe.observe(frame): the same frame's elbow and shoulder markers (--human arm only).
  void observe(const perception::HandMeasurement& frame, pipeline::PlanningPipeline& pipe);

 private:
  std::unique_ptr<human::HumanMotion> motion_;
  std::string source_;
  std::size_t segment_gated_ = 0;
  bool walks_along_ = false;
  bool observed_ = false;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 0.0};
  human::HumanPose pose_;
  Eigen::Vector3d noisy(const Eigen::Vector3d& p);
};

}  // namespace hri::sim
