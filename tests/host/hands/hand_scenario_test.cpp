// Replays of recorded hand motion: lost detections and the camera's single-frame depth jumps.
#include "hands/hand_scenario.hpp"

#include "hands/replay_speed_gate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace hri::hands {
namespace {

std::string writeRecording(const std::string& name, int frames, int spike_at, int nan_at) {
  const std::string path = std::string(HRI_BINARY_DIR) + "/" + name;
  std::ofstream f(path);
  for (int i = 0; i < frames; ++i) {
    // The right wrist (columns 4-6) at rest at depth 0.70 m; one frame jumps 0.28 m deeper.
    const double depth = i == spike_at ? 0.98 : 0.70;
    if (i == nan_at) {
      f << "0.1 0.2 0.7 nan nan nan\n";
    } else {
      f << "0.1 0.2 0.7 -0.2 -0.1 " << depth << "\n";
    }
  }
  return path;
}

TEST(ReplayScenario, FollowsTheHandNotTheCamerasDepthJumps) {
  const Workspace ws;
  std::string error;
  const auto hand =
      makeScenario("replay:" + writeRecording("spike.txt", 30, 12, -1), ws, {}, error);
  ASSERT_NE(hand, nullptr) << error;
  Eigen::Vector3d at_rest, at_spike;
  ASSERT_TRUE(hand->position(5.0 / 15.0, at_rest));
  ASSERT_TRUE(hand->position(12.0 / 15.0, at_spike));
  EXPECT_LT((at_spike - at_rest).norm(), 1e-9);  // the raw frame is 0.28 m away
}

// Three jumped frames in a row are beyond the 5-frame median's reach; the speed gate removes them.
TEST(ReplayScenario, AJumpLongerThanTheMedianRemovesIsGated) {
  const std::string path = std::string(HRI_BINARY_DIR) + "/long_spike.txt";
  {
    std::ofstream f(path);
    for (int i = 0; i < 30; ++i) {
      const double depth = i >= 12 && i <= 14 ? 1.0 : 0.70;  // 0.3 m for 0.2 s: 4.5 m/s out
      f << "0.1 0.2 0.7 -0.2 -0.1 " << depth << "\n";
    }
  }
  std::string error;
  const auto hand = makeScenario("replay:" + path, Workspace{}, {}, error);
  ASSERT_NE(hand, nullptr) << error;
  EXPECT_EQ(hand->gatedSamples(), 3u);
  Eigen::Vector3d at_rest, p;
  ASSERT_TRUE(hand->position(5.0 / 15.0, at_rest));
  for (int i = 10; i <= 17; ++i) {
    ASSERT_TRUE(hand->position(i / 15.0, p));
    EXPECT_LT((p - at_rest).norm(), 1e-9) << "frame " << i;
  }
}

// The recording that showed it (a 0.47 m depth jump for 3-4 frames, 7 m/s after the median):
// no replayed step is faster than the gate's 3 m/s.
TEST(ReplayScenario, TheReplayedHandIsNeverFasterThanTheGate) {
  std::string error;
  const auto hand =
      makeScenario("replay:" HRI_SOURCE_DIR "/tests/data/human-assembly/Task5/Human2/trial2.txt",
                   Workspace{}, {}, error);
  ASSERT_NE(hand, nullptr) << error;
  EXPECT_GT(hand->gatedSamples(), 0u);
  Eigen::Vector3d prev, p;
  ASSERT_TRUE(hand->position(0.0, prev));
  double fastest = 0.0;
  const double dt = 1.0 / 15.0;
  for (int k = 1; hand->position(k * dt, p); ++k) {
    fastest = std::max(fastest, (p - prev).norm() / dt);
    prev = p;
  }
  EXPECT_LE(fastest, kMaxReplayHandSpeedMps + 1e-9);
  EXPECT_GT(fastest, 0.5);  // the hand does move
}

TEST(ReplayScenario, ALostDetectionIsAGapNotAnError) {
  const Workspace ws;
  std::string error;
  const auto hand = makeScenario("replay:" + writeRecording("lost.txt", 30, -1, 10), ws, {}, error);
  ASSERT_NE(hand, nullptr) << error;
  Eigen::Vector3d p;
  EXPECT_TRUE(hand->position(10.0 / 15.0, p));  // bridged between frames 9 and 11
  EXPECT_TRUE(hand->position(29.0 / 15.0, p));  // later frames keep their recorded times
  EXPECT_FALSE(hand->position(30.0 / 15.0 + 0.01, p));
  // The shipped recording with two lost right-wrist frames replays too.
  EXPECT_NE(
      makeScenario("replay:" HRI_SOURCE_DIR "/tests/data/human-assembly/Task3/Human2/trial2.txt",
                   ws, {}, error),
      nullptr)
      << error;
}

TEST(ReplayScenario, MalformedLinesAreNamed) {
  const std::string path = std::string(HRI_BINARY_DIR) + "/bad_replay.txt";
  std::ofstream(path) << "0.1 0.2 0.7 -0.2 -0.1 0.7\n0.1 0.2 0.7 -0.2 x 0.7\n";
  std::string error;
  EXPECT_EQ(makeScenario("replay:" + path, Workspace{}, {}, error), nullptr);
  EXPECT_NE(error.find("line 2: expected at least 6 numbers"), std::string::npos) << error;
}

// csv replays (t,x,y,z): time must increase, nan rows are gaps, millimetres are refused.
TEST(ReplayScenario, CsvTimeOrderGapsAndUnitsAreChecked) {
  const std::string dir = std::string(HRI_BINARY_DIR) + "/";
  std::string error;
  std::ofstream(dir + "back.csv") << "t,x,y,z\n0.0,0.5,0,0.3\n0.1,0.5,0,0.3\n0.05,0.5,0,0.3\n";
  EXPECT_EQ(makeScenario("replay:" + dir + "back.csv", Workspace{}, {}, error), nullptr);
  EXPECT_NE(error.find("line 4: time goes backwards"), std::string::npos) << error;
  std::ofstream(dir + "repeat.csv") << "t,x,y,z\n0.0,0.5,0,0.3\n0.0,0.5,0,0.3\n";
  EXPECT_EQ(makeScenario("replay:" + dir + "repeat.csv", Workspace{}, {}, error), nullptr);
  EXPECT_NE(error.find("line 3: time repeated"), std::string::npos) << error;
  std::ofstream(dir + "mm.csv") << "t,x,y,z\n0.0,500,0,300\n0.1,510,0,300\n";
  EXPECT_EQ(makeScenario("replay:" + dir + "mm.csv", Workspace{}, {}, error), nullptr);
  EXPECT_NE(error.find("millimetres"), std::string::npos) << error;
  std::ofstream(dir + "gap.csv") << "t,x,y,z\n0.0,0.5,0,0.3\n0.1,nan,nan,nan\n0.2,0.7,0,0.3\n";
  const auto hand = makeScenario("replay:" + dir + "gap.csv", Workspace{}, {}, error);
  ASSERT_NE(hand, nullptr) << error;
  Eigen::Vector3d p;
  ASSERT_TRUE(hand->position(0.1, p));
  EXPECT_NEAR(p.x(), 0.6, 1e-12);  // bridged across the lost row
}

}  // namespace
}  // namespace hri::hands
