#pragma once
// A recorded arm: the right arm of a human-assembly recording with every keypoint (18 columns:
// both arms' wrist, elbow, shoulder), replayed as a whole instead of through the pose model. Each
// keypoint is cleaned like the replayed hand (hands::cleanRecordedKeypoint: median of 5, speed
// gate) and placed by the hand replay's own mapping (hands::RecordingPlacement), so the recorded
// wrist is the replayed hand. The hand point is the wrist moved on along the forearm
// (handPointFromWrist: the recordings have no hand keypoint).
//
// Segment lengths are checked per frame: an elbow whose upper arm or forearm is implausible for a
// person (outside [kMinSegmentFraction, kMaxSegmentFraction] x the anthropometric length of
// `body`) is a keypoint error; the elbow and shoulder of that frame are dropped and interpolated
// over (`segmentGatedFrames`). The wrist is never changed here: it is the replayed hand.
#include <cstddef>
#include <string>
#include <vector>

#include "hands/ha_replay.hpp"
#include "human/human_motion.hpp"

namespace hri::human {

// The recordings' fitted skeletons are 0.64-0.86 (upper arm) and 0.76-0.88 (forearm) of the
// reference adult's segments (all 20 human-assembly trials; each trial has constant lengths), and
// dimensionsForStature spans 0.69-1.26: half to one and a half times the table is what a person
// and a keypoint fit can give, and well outside it is a keypoint on the wrong surface.
inline constexpr double kMinSegmentFraction = 0.5;
inline constexpr double kMaxSegmentFraction = 1.5;

class RecordedArm : public HumanMotion {
 public:
  // Reads source.path (every row needs kFullArmColumns numbers; nan marks a lost keypoint).
  // false + error naming the file and line for a file that is not a full-arm recording.
  bool load(const hands::HumanAssemblySource& source, const BodyDimensions& body,
            std::string& error);
  bool poseAt(double t, HumanPose& out) const override;
  const BodyDimensions& body() const override { return body_; }
  // Frames whose elbow and shoulder were dropped for implausible segment lengths.
  std::size_t segmentGatedFrames() const { return segment_gated_; }
  // Samples the speed gate replaced, per keypoint (wrist: the replay's own figure).
  std::size_t speedGatedSamples() const { return speed_gated_; }

 private:
  struct Track {  // one keypoint in the robot frame, at scenario times
    std::vector<double> t;
    std::vector<Eigen::Vector3d> p;
    bool at(double time, Eigen::Vector3d& out) const;  // interpolated, held at the ends
  };
  Track wrist_, elbow_, shoulder_;
  BodyDimensions body_;
  std::size_t segment_gated_ = 0;
  std::size_t speed_gated_ = 0;
};

}  // namespace hri::human
