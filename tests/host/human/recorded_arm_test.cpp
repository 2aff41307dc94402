#include "human/recorded_arm.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hands/ha_replay.hpp"
#include "hands/hand_scenario.hpp"

namespace hri::human {
namespace {

// 60 frames of Task1/Human2/trial1 with all 18 columns (tests/data/human-assembly-arm/README.md).
const std::string kExcerpt =
    HRI_SOURCE_DIR "/tests/data/human-assembly-arm/task1_human2_trial1_lines801-860.txt";

hands::Workspace workspace() {
  hands::Workspace ws;
  ws.middle = Eigen::Vector3d(0.55, 0.0, 0.3);
  return ws;
}

std::vector<std::vector<double>> readRows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    if (!v.empty()) rows.push_back(v);
  }
  return rows;
}

Eigen::Vector3d column(const std::vector<double>& row, int c) {
  return {row[c], row[c + 1], row[c + 2]};
}

// The hand replay of `path` (seed 0) and the recorded arm built from it.
struct Replayed {
  std::unique_ptr<hands::HandScenario> hand;
  RecordedArm arm;
  bool ok = false;
  int columns = 0;
  std::string error;
};
void replay(const std::string& path, Replayed& r, unsigned seed = 0) {
  r.hand = hands::makeScenario("replay:" + path, workspace(), {seed, 1.5}, r.error);
  ASSERT_NE(r.hand, nullptr) << r.error;
  const auto* rh = dynamic_cast<const hands::ReplayHand*>(r.hand.get());
  ASSERT_NE(rh, nullptr);
  ASSERT_NE(rh->humanAssemblySource(), nullptr);
  r.columns = rh->humanAssemblySource()->columns;
  r.ok = r.arm.load(*rh->humanAssemblySource(), referenceAdult(), r.error);
}

TEST(RecordedArm, WristIsTheReplayedHandAndElbowAndShoulderAreTheRecordingsMapped) {
  Replayed r;
  replay(kExcerpt, r);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.columns, 18);
  EXPECT_EQ(r.arm.segmentGatedFrames(), 0u);
  // The expected elbow and shoulder: the right arm's columns, cleaned like the hand, placed by
  // the cleaned right wrist's mean.
  const auto rows = readRows(kExcerpt);
  ASSERT_EQ(rows.size(), 60u);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> w, e, s;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    t.push_back(k / 15.0);
    w.push_back(column(rows[k], 3));
    e.push_back(column(rows[k], 9));
    s.push_back(column(rows[k], 15));
  }
  const std::vector<Eigen::Vector3d> raw_w = w, raw_e = e, raw_s = s;
  hands::cleanRecordedKeypoint(t, w);
  hands::cleanRecordedKeypoint(t, e);
  hands::cleanRecordedKeypoint(t, s);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : w) mean += x;
  mean /= static_cast<double>(w.size());
  // The mapping written out: depth along -x, image right along -y, image down along -z.
  const Eigen::Vector3d anchor = workspace().middle + Eigen::Vector3d(0.25, 0.0, 0.05);
  auto toRobot = [&](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(anchor.x() - (c.z() - mean.z()), anchor.y() - (c.x() - mean.x()),
                           anchor.z() - (c.y() - mean.y()));
  };
  HumanPose pose;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_TRUE(r.arm.poseAt(t[k], pose)) << k;
    ASSERT_EQ(pose.arms, 1);
    const ArmPose& a = pose.arm[0];
    Eigen::Vector3d hand;
    ASSERT_TRUE(r.hand->position(t[k], hand));
    EXPECT_LT((a.wrist - hand).norm(), 1e-9) << k;
    EXPECT_LT((a.wrist - toRobot(w[k])).norm(), 1e-9) << k;
    EXPECT_LT((a.elbow - toRobot(e[k])).norm(), 1e-9) << k;
    EXPECT_LT((a.shoulder - toRobot(s[k])).norm(), 1e-9) << k;
    // The right arm, not the left: the recording's own (constant) segment lengths.
    EXPECT_NEAR((a.elbow - a.shoulder).norm(), (raw_e[k] - raw_s[k]).norm(), 0.02) << k;
    EXPECT_NEAR((a.wrist - a.elbow).norm(), (raw_w[k] - raw_e[k]).norm(), 0.02) << k;
    EXPECT_GT((a.elbow - toRobot(column(rows[k], 6))).norm(), 0.1) << k;  // the left elbow
    // The hand point: the wrist moved on along the forearm by hand_center_m.
    EXPECT_NEAR((a.hand - a.wrist).norm(), referenceAdult().hand_center_m, 1e-9);
    EXPECT_NEAR((a.hand - a.wrist).normalized().dot((a.wrist - a.elbow).normalized()), 1.0, 1e-9);
    EXPECT_TRUE(a.reached);
  }
  // Between frames the wrist still is the replayed hand; outside the recording nobody is there.
  for (double tm = 0.01; tm < t.back(); tm += 0.1) {
    Eigen::Vector3d hand;
    ASSERT_TRUE(r.hand->position(tm, hand) && r.arm.poseAt(tm, pose));
    EXPECT_LT((pose.arm[0].wrist - hand).norm(), 1e-9) << tm;
  }
  EXPECT_FALSE(r.arm.poseAt(t.back() + 0.1, pose));
  EXPECT_FALSE(r.arm.poseAt(-0.1, pose));
}

TEST(RecordedArm, FollowsTheReplaysRandomStartInTime) {
  // A seed != 0 starts the replay at a random point of a recording longer than 10 s: the arm
  // keeps the hand's time base (the excerpt 4 times over: 16 s, shifted by up to 6 s).
  const auto rows = readRows(kExcerpt);
  const std::string path = ::testing::TempDir() + "recorded_arm_long.txt";
  {
    std::ofstream out(path);
    out.precision(17);
    for (int rep = 0; rep < 4; ++rep) {
      for (const auto& v : rows) {
        for (double x : v) out << x << ' ';
        out << '\n';
      }
    }
  }
  Replayed r;
  replay(path, r, 7);
  ASSERT_TRUE(r.ok) << r.error;
  const auto* rh = dynamic_cast<const hands::ReplayHand*>(r.hand.get());
  ASSERT_NE(rh, nullptr);
  EXPECT_LT(rh->humanAssemblySource()->frame0_t, -0.5);  // this seed shifts it
  HumanPose pose;
  int n = 0;
  for (double tm = -8.0; tm < 16.0; tm += 0.13) {
    Eigen::Vector3d hand;
    const bool present = r.hand->position(tm, hand);
    ASSERT_EQ(present, r.arm.poseAt(tm, pose)) << tm;
    if (!present) continue;
    EXPECT_LT((pose.arm[0].wrist - hand).norm(), 1e-9) << tm;
    ++n;
  }
  EXPECT_GT(n, 50);
  std::remove(path.c_str());
}

TEST(RecordedArm, ImplausibleSegmentLengthsAreGapsInterpolatedOver) {
  // A corrupted copy: for frames 20-29 the right elbow is pulled 70 % of the way to the shoulder
  // (upper arm 0.08 m, below half the table's 0.326 m). 0.18 m in one frame is 2.7 m/s, under the
  // speed gate, and 10 frames outlast the median: only the segment check catches it.
  const auto rows = readRows(kExcerpt);
  const std::string path = ::testing::TempDir() + "recorded_arm_corrupted.txt";
  {
    std::ofstream out(path);
    out.precision(17);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      std::vector<double> v = rows[k];
      if (k >= 20 && k < 30) {
        for (int a = 0; a < 3; ++a) v[9 + a] = v[15 + a] + 0.3 * (v[9 + a] - v[15 + a]);
      }
      for (double x : v) out << x << ' ';
      out << '\n';
    }
  }
  Replayed clean, bad;
  replay(kExcerpt, clean);
  replay(path, bad);
  ASSERT_TRUE(clean.ok && bad.ok) << clean.error << bad.error;
  EXPECT_EQ(clean.arm.segmentGatedFrames(), 0u);
  EXPECT_EQ(bad.arm.segmentGatedFrames(), 10u);
  HumanPose pc, pb;
  for (int k = 20; k < 30; ++k) {
    ASSERT_TRUE(clean.arm.poseAt(k / 15.0, pc) && bad.arm.poseAt(k / 15.0, pb));
    const ArmPose &c = pc.arm[0], &b = pb.arm[0];
    EXPECT_LT((b.wrist - c.wrist).norm(), 1e-12) << k;  // the replayed hand is not touched
    // Interpolated between frames 19 and 30: a person's upper arm again, near the true elbow
    // (the corrupted one is 0.18 m away).
    EXPECT_GT((b.elbow - b.shoulder).norm(), kMinSegmentFraction * referenceAdult().upper_arm_m);
    EXPECT_LT((b.elbow - c.elbow).norm(), 0.08) << k;
  }
  std::remove(path.c_str());
}

TEST(RecordedArm, AWristOnlyFileIsNotARecordedArm) {
  Replayed r;
  replay(HRI_SOURCE_DIR "/tests/data/human-assembly/Task1/Human2/trial1.txt", r);
  EXPECT_EQ(r.columns, 6);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("line 1: expected 18 numbers"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace hri::human
