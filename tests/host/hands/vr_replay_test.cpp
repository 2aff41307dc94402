// VR pick-and-place trials as replayed hands: the documented axes and placement, the trial
// chosen by '#N' or by the seed, and broken files named with their line.
#include "hands/vr_replay.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hri::hands {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

Workspace workspace() {
  Workspace ws;
  ws.middle = Eigen::Vector3d(0.5, 0.0, 0.3);
  return ws;
}

const char* kTwoTrials =
    "trial,t,x,y,z\n"
    "1,0.0,0.0,1.0,0.0\n"
    "1,0.1,0.2,1.0,0.0\n"  // the person's hand moves to their right
    "1,0.2,0.2,1.2,0.4\n"  // then up and forward (toward the robot)
    "2,0.0,3.0,1.0,3.0\n"
    "2,0.1,3.0,1.0,3.1\n";

TEST(VrReplay, UnityAxesBecomeTheRobotFrameFacingTheRobot) {
  EXPECT_TRUE(vrToRobotAxes({0, 0, 1}).isApprox(Eigen::Vector3d(-1, 0, 0)));  // forward: to it
  EXPECT_TRUE(vrToRobotAxes({1, 0, 0}).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(vrToRobotAxes({0, 1, 0}).isApprox(Eigen::Vector3d(0, 0, 1)));  // up stays up
}

TEST(VrReplay, TheTrialIsPlacedAroundTheWorkspaceAnchorWithItsMotionKept) {
  const std::string f = writeFile("hri_vr_two.csv", kTwoTrials);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  int chosen = 0;
  std::string error;
  ASSERT_TRUE(loadVrReplay(f, 1, 0, workspace(), t, p, chosen, error)) << error;
  EXPECT_EQ(chosen, 1);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(t[0], -kVrLeadInS) << "held before the trial starts";
  EXPECT_EQ(p[0], p[1]);
  t.erase(t.begin());
  p.erase(p.begin());
  Eigen::Vector3d mean = (p[0] + p[1] + p[2]) / 3.0;
  EXPECT_TRUE(mean.isApprox(Eigen::Vector3d(0.75, 0.0, 0.35), 1e-12));
  // A trial reaching below the table and into the base column is moved up and away, as a whole.
  const std::string low =
      writeFile("hri_vr_low.csv",
                "trial,t,x,y,z\n1,0,0,1.0,0\n1,0.2,0,0.5,0.75\n1,0.4,0,0.0,1.5\n"
                "1,0.6,0,1.0,0\n1,0.8,0,2.0,-1.5\n");
  ASSERT_TRUE(loadVrReplay(low, 1, 0, workspace(), t, p, chosen, error)) << error;
  p.erase(p.begin());
  double min_x = 1e9, min_z = 1e9;
  for (const Eigen::Vector3d& q : p) {
    min_x = std::min(min_x, q.x());
    min_z = std::min(min_z, q.z());
  }
  EXPECT_NEAR(min_x, kVrMinFrontM, 1e-12);
  EXPECT_NEAR(min_z, kVrMinHeightM, 1e-12);
  EXPECT_TRUE((p[4] - p[0]).isApprox(Eigen::Vector3d(1.5, 0.0, 1.0), 1e-12)) << "motion kept";
  ASSERT_TRUE(loadVrReplay(f, 1, 0, workspace(), t, p, chosen, error)) << error;
  EXPECT_TRUE((p[2] - p[1]).isApprox(Eigen::Vector3d(0, 0.2, 0), 1e-12));
  EXPECT_TRUE((p[3] - p[2]).isApprox(Eigen::Vector3d(-0.4, 0, 0.2), 1e-12));
  EXPECT_DOUBLE_EQ(t.back(), 0.2);
  // Without '#N' the seed picks: seed 0 the first trial, seed 1 the second of two.
  ASSERT_TRUE(loadVrReplay(f, 0, 1, workspace(), t, p, chosen, error)) << error;
  EXPECT_EQ(chosen, 2);
  EXPECT_EQ(p.size(), 3u);
}

TEST(VrReplay, BrokenFilesSayWhatAndWhere) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  int chosen = 0;
  std::string error;
  const Workspace ws = workspace();
  EXPECT_FALSE(
      loadVrReplay(writeFile("hri_vr_h.csv", "t,x,y,z\n0,0,0,0\n"), 0, 0, ws, t, p, chosen, error));
  EXPECT_NE(error.find(":1: expected the header"), std::string::npos) << error;
  EXPECT_FALSE(
      loadVrReplay(writeFile("hri_vr_back.csv", "trial,t,x,y,z\n1,0.5,0,1,0\n1,0.4,0,1,0\n"), 0, 0,
                   ws, t, p, chosen, error));
  EXPECT_NE(error.find(":3: trial 1: time goes backwards"), std::string::npos) << error;
  EXPECT_FALSE(loadVrReplay(writeFile("hri_vr_nan.csv", "trial,t,x,y,z\n1,0,nan,1,0\n"), 0, 0, ws,
                            t, p, chosen, error));
  EXPECT_NE(error.find(":2: non-finite position"), std::string::npos) << error;
  EXPECT_FALSE(loadVrReplay(writeFile("hri_vr_mm.csv", "trial,t,x,y,z\n1,0,300,1200,40\n"), 0, 0,
                            ws, t, p, chosen, error));
  EXPECT_NE(error.find("millimetres"), std::string::npos) << error;
  EXPECT_FALSE(
      loadVrReplay(writeFile("hri_vr_two2.csv", kTwoTrials), 7, 0, ws, t, p, chosen, error));
  EXPECT_NE(error.find("no trial 7"), std::string::npos) << error;
  EXPECT_FALSE(loadVrReplay("/nonexistent/vr.csv.gz", 0, 0, ws, t, p, chosen, error));
}

}  // namespace
}  // namespace hri::hands
