#include "prediction/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace hri::prediction {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(HumanAssembly, LoadsTheShippedWristData) {
  const auto r = loadHumanAssembly(HRI_SOURCE_DIR "/tests/data/human-assembly", 15.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trajectories.size(), 40u);  // 5 tasks x 2 people x 2 trials x 2 wrists
  size_t samples = 0, missing = 0;
  for (const auto& t : r.trajectories) {
    samples += t.t.size();
    for (auto v : t.valid) missing += v ? 0 : 1;
    EXPECT_TRUE(t.person == "Human1" || t.person == "Human2") << t.name;
  }
  EXPECT_EQ(samples, 2u * 20494u);
  EXPECT_GT(missing, 0u);  // Task3/Human2/trial2 loses the right wrist ("nan")
  EXPECT_NEAR(r.trajectories[0].t[15], 1.0, 1e-12);
}

TEST(HumanAssembly, ReportsBadDirectoriesAndRates) {
  EXPECT_FALSE(loadHumanAssembly("/nonexistent/dir", 15.0).ok);
  const auto r = loadHumanAssembly(HRI_SOURCE_DIR "/tests/data/human-assembly", -1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("rate"), std::string::npos);
}

TEST(CsvTrajectory, LoadsAndRejectsMalformedFiles) {
  auto ok = loadCsvTrajectory(writeTemp("hri_pred_ok.csv", "t,x,y,z\n0,0,0,1\n0.1,0.01,0,1\n"));
  ASSERT_TRUE(ok.ok) << ok.error;
  ASSERT_EQ(ok.trajectories[0].t.size(), 2u);
  EXPECT_DOUBLE_EQ(ok.trajectories[0].p[1].x(), 0.01);

  auto header = loadCsvTrajectory(writeTemp("hri_pred_h.csv", "time,x,y,z\n0,0,0,1\n0.1,0,0,1\n"));
  EXPECT_FALSE(header.ok);
  EXPECT_NE(header.error.find("header"), std::string::npos);
  auto order = loadCsvTrajectory(writeTemp("hri_pred_o.csv", "t,x,y,z\n0,0,0,1\n0,0,0,1\n"));
  EXPECT_FALSE(order.ok);
  EXPECT_NE(order.error.find(":3:"), std::string::npos) << order.error;
  auto cols = loadCsvTrajectory(writeTemp("hri_pred_c.csv", "t,x,y,z\n0,0,0\n"));
  EXPECT_FALSE(cols.ok);
  auto nan = loadCsvTrajectory(writeTemp("hri_pred_n.csv", "t,x,y,z\n0,0,0,1\n0.1,nan,0,1\n"));
  EXPECT_FALSE(nan.ok);
  EXPECT_FALSE(loadCsvTrajectory("/nonexistent.csv").ok);
}

TEST(CsvTrajectory, NanRowsAreGapsAndTimeErrorsNameTheLine) {
  auto gap = loadCsvTrajectory(
      writeTemp("hri_pred_gap.csv", "t,x,y,z\n0,0,0,1\n0.1,nan,nan,nan\n0.2,0,0,1\n"));
  ASSERT_TRUE(gap.ok) << gap.error;
  EXPECT_EQ(gap.trajectories[0].valid[1], 0);
  auto back =
      loadCsvTrajectory(writeTemp("hri_pred_back.csv", "t,x,y,z\n0,0,0,1\n0.2,0,0,1\n0.1,0,0,1\n"));
  EXPECT_FALSE(back.ok);
  EXPECT_NE(back.error.find("hri_pred_back.csv:4: time goes backwards"), std::string::npos)
      << back.error;
  auto vr = loadCsvTrajectory(writeTemp("hri_pred_vr.csv", "trial,t,x,y,z\n1,0,0,0,1\n"));
  EXPECT_NE(vr.error.find("vr-pick-place"), std::string::npos) << vr.error;
}

TEST(CheckUnits, MillimetresAndMillisecondsAreRefused) {
  std::string mm = "t,x,y,z\n", ms = "t,x,y,z\n", slow_mm = "t,x,y,z\n";
  for (int i = 0; i < 30; ++i) {
    mm += std::to_string(i / 30.0) + "," + std::to_string(300.0 + 5 * i) + ",100,800\n";
    ms += std::to_string(i * 33.3) + "," + std::to_string(0.3 + 0.005 * i) + ",0.1,0.8\n";
    if (i < 8) slow_mm += std::to_string(i / 30.0) + "," + std::to_string(0.5 * i) + ",1,2\n";
  }
  auto a = loadCsvTrajectory(writeTemp("hri_pred_mm.csv", mm));
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.error.find("looks like millimetres"), std::string::npos) << a.error;
  auto b = loadCsvTrajectory(writeTemp("hri_pred_ms.csv", ms));
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.error.find("milliseconds"), std::string::npos) << b.error;
  auto c = loadCsvTrajectory(writeTemp("hri_pred_slowmm.csv", slow_mm));  // within 5 m, 15 m/s
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.error.find("median hand speed"), std::string::npos) << c.error;
  // human-assembly at a wrong --rate: the same check names the assumed rate.
  const auto r = loadHumanAssembly(HRI_SOURCE_DIR "/tests/data/human-assembly", 2.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("assumed"), std::string::npos) << r.error;
}

TEST(VrPickPlace, LoadsTheHeldOutSampleAndChecksTrials) {
  const auto r = loadTrajectories(HRI_SOURCE_DIR "/tests/data/vr-pick-place", "auto", 15.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.trajectories.size(), 1u);
  const HandTrajectory& t = r.trajectories[0];
  EXPECT_EQ(t.person, "p19");
  EXPECT_EQ(t.task, "office_object");
  EXPECT_EQ(t.t.size(), 2239u);
  std::string fmt;
  ASSERT_TRUE(loadTrajectories(HRI_SOURCE_DIR "/tests/data/human-assembly", "auto", 15.0, &fmt).ok);
  EXPECT_EQ(fmt, "human-assembly");

  const std::string dir = (std::filesystem::temp_directory_path() / "hri_vr_bad").string();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/kitchen_cube_p1.csv")
      << "trial,t,x,y,z\n1,0,0,1,0\n1,0.011,0,1,0\n2,0,0,1,0\n1,0.02,0,1,0\n";
  auto again = loadVrPickPlace(dir);
  EXPECT_FALSE(again.ok);
  EXPECT_NE(again.error.find("kitchen_cube_p1.csv:5: trial 1 appears again"), std::string::npos)
      << again.error;
  std::ofstream(dir + "/kitchen_cube_p1.csv") << "trial,t,x,y,z\n1,0,0,1,0\n1,0,0,1,0\n";
  auto repeated = loadVrPickPlace(dir);
  EXPECT_NE(repeated.error.find(":3: trial 1: time repeated"), std::string::npos) << repeated.error;
  std::ofstream(dir + "/kitchen_cube_p1.csv") << "t,x,y,z\n0,0,1,0\n";
  EXPECT_NE(loadVrPickPlace(dir).error.find("expected the header 'trial,t,x,y,z'"),
            std::string::npos);
}

TEST(InterpolateRaw, InterpolatesAndRefusesGapsAndOutside) {
  HandTrajectory t;
  t.t = {0.0, 0.1, 0.2};
  t.p = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
         Eigen::Vector3d::Constant(std::nan(""))};
  t.valid = {1, 1, 0};
  Eigen::Vector3d p;
  ASSERT_TRUE(interpolateRaw(t, 0.05, &p));
  EXPECT_NEAR(p.x(), 0.5, 1e-12);
  EXPECT_FALSE(interpolateRaw(t, 0.15, &p));
  EXPECT_FALSE(interpolateRaw(t, 0.3, &p));
  EXPECT_FALSE(interpolateRaw(t, -0.1, &p));
}

}  // namespace
}  // namespace hri::prediction
