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
