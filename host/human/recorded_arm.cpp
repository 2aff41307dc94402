#include "human/recorded_arm.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace hri::human {

bool RecordedArm::Track::at(double time, Eigen::Vector3d& out) const {
  if (t.empty()) return false;
  if (t.size() == 1 || time <= t.front()) {
    out = p.front();
    return true;
  }
  if (time >= t.back()) {
    out = p.back();
    return true;
  }
  // The same interpolation as hands::ReplayHand, so the wrist is the replayed hand.
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = std::clamp<std::size_t>(it - t.begin(), 1, t.size() - 1);
  const double s = (time - t[i - 1]) / (t[i] - t[i - 1]);
  out = p[i - 1] + s * (p[i] - p[i - 1]);
  return true;
}

namespace {

struct Raw {  // one keypoint's finite samples in the camera frame
  std::vector<int> frame;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
};

bool plausible(double length, double table) {
  return length >= kMinSegmentFraction * table && length <= kMaxSegmentFraction * table;
}

}  // namespace

bool RecordedArm::load(const hands::HumanAssemblySource& source, const BodyDimensions& body,
                       std::string& error) {
  body_ = body;
  segment_gated_ = speed_gated_ = 0;
  std::ifstream in(source.path);
  if (!in) {
    error = source.path + ": cannot open file";
    return false;
  }
  const int cols[3] = {hands::kRightWristColumn, hands::kRightElbowColumn,
                       hands::kRightShoulderColumn};
  Raw raw[3];
  std::string line;
  int lineno = 0, frame = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> v;
    const bool numbers = hands::parseRecordingRow(line, v);  // "nan": a lost keypoint
    if (!numbers || static_cast<int>(v.size()) < hands::kFullArmColumns) {
      error = source.path + ": line " + std::to_string(lineno) + ": expected " +
              std::to_string(hands::kFullArmColumns) +
              " numbers (wrists, elbows, shoulders xyz) for a recorded arm";
      return false;
    }
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d c(v[cols[k]], v[cols[k] + 1], v[cols[k] + 2]);
      if (!c.allFinite()) continue;  // a lost keypoint is a gap
      raw[k].frame.push_back(frame);
      raw[k].t.push_back(static_cast<double>(frame) / hands::kHumanAssemblyRateHz);
      raw[k].p.push_back(c);
    }
    ++frame;
  }
  for (int k = 0; k < 3; ++k) {
    if (raw[k].p.size() < 2) {
      error = source.path + ": fewer than 2 samples of the right " +
              (k == 0   ? "wrist"
               : k == 1 ? "elbow"
                        : "shoulder");
      return false;
    }
    const std::size_t g = hands::cleanRecordedKeypoint(raw[k].t, raw[k].p);
    if (k > 0) speed_gated_ += g;
  }
  Track* tracks[3] = {&wrist_, &elbow_, &shoulder_};
  for (int k = 0; k < 3; ++k) {
    Track& tr = *tracks[k];
    tr.t.clear();
    tr.p.clear();
    for (std::size_t i = 0; i < raw[k].p.size(); ++i) {
      tr.t.push_back(raw[k].t[i] + source.frame0_t);
      tr.p.push_back(source.placement.toRobot(raw[k].p[i]));
    }
  }
  // Segment lengths: a frame whose elbow makes an implausible upper arm or forearm loses its
  // elbow and shoulder samples (interpolated over from the frames around it).
  std::vector<bool> drop_elbow(elbow_.p.size(), false), drop_shoulder(shoulder_.p.size(), false);
  for (std::size_t i = 0; i < elbow_.p.size(); ++i) {
    Eigen::Vector3d w, s;
    wrist_.at(elbow_.t[i], w);
    shoulder_.at(elbow_.t[i], s);
    const Eigen::Vector3d& e = elbow_.p[i];
    if (plausible((e - s).norm(), body.upper_arm_m) && plausible((w - e).norm(), body.forearm_m)) {
      continue;
    }
    drop_elbow[i] = true;
    ++segment_gated_;
    const auto& sf = raw[2].frame;
    const auto it = std::lower_bound(sf.begin(), sf.end(), raw[1].frame[i]);
    if (it != sf.end() && *it == raw[1].frame[i]) drop_shoulder[it - sf.begin()] = true;
  }
  auto keep = [](Track& tr, const std::vector<bool>& drop) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < tr.p.size(); ++i) {
      if (drop[i]) continue;
      tr.t[n] = tr.t[i];
      tr.p[n] = tr.p[i];
      ++n;
    }
    tr.t.resize(n);
    tr.p.resize(n);
  };
  keep(elbow_, drop_elbow);
  keep(shoulder_, drop_shoulder);
  if (elbow_.p.empty() || shoulder_.p.empty()) {
    error = source.path + ": no frame has plausible upper arm and forearm lengths";
    return false;
  }
  return true;
}

bool RecordedArm::poseAt(double t, HumanPose& out) const {
  out.arms = 0;
  // Present exactly while the replayed hand is (hands::ReplayHand::position).
  if (wrist_.t.size() < 2 || t < wrist_.t.front() || t > wrist_.t.back()) return false;
  ArmPose& a = out.arm[0];
  wrist_.at(t, a.wrist);
  elbow_.at(t, a.elbow);
  shoulder_.at(t, a.shoulder);
  a.hand = handPointFromWrist(body_, a.elbow, a.wrist);
  a.reached = true;  // the recording is where the arm is
  out.arms = 1;
  return true;
}

}  // namespace hri::human
