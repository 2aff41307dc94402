// hri run from camera to drives: a recording made by hri render-scene (a hand with a marker
// crossing in front of the arm's path, with ground truth) goes through perception, the planning
// pipeline and the plan codec to the in-process executor and drives; the measured arm never
// touches the recorded hand while it moves, completes moves, and is at rest after the last plan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

TEST(HriRunCamera, TumRecordingThroughPerceptionToTheDrives) {
  const auto dir = std::filesystem::path(HRI_BINARY_DIR) / "test-out" / "hri-run-camera";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string seq = (dir / "seq").string();
  const std::string path =
      std::string(HRI_SOURCE_DIR) + "/tests/data/camera-crossing/hand_path.csv";
  const hri::test::CliRun render =
      hri::test::runCli("render-scene --out " + seq + " --trajectory " + path);
  ASSERT_EQ(render.code, 0) << render.out;
  const std::string report = (dir / "run.json").string();
  const hri::test::CliRun r =
      hri::test::runCli("run --bus loopback --fast --duration 9 --camera tum:" + seq + " --calib " +
                        seq + "/calibration.yml --report " + report);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream f(report);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scenario"], "tum:" + seq);
  EXPECT_GT(j["clearance_samples"].get<int>(), 300) << "the recorded hand is the truth";
  EXPECT_LT(j["min_clearance_m"].get<double>(), 0.4) << "the hand crosses near the arm's path";
  EXPECT_GT(j["frame_to_plan_ms"]["frames"].get<int>(), 200) << "frames reached the executor";
  EXPECT_EQ(j["collisions_while_moving"], 0);
  EXPECT_GE(j["moves_completed"].get<int>(), 2);
  EXPECT_TRUE(j["at_rest_after_stop"].get<bool>());
  EXPECT_EQ(j["plans_not_at_rest"], 0);
  EXPECT_TRUE(j["passed"].get<bool>());
}

}  // namespace
