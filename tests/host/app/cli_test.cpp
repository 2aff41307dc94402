// The hri CLI end to end: exit codes (0 ok, 2 bad input) and clear messages for wrong flags,
// unknown names and broken files; the main job's outputs exist and parse.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

using hri::test::CliRun;
CliRun run(const std::string& args) {
  return hri::test::runCli(args);
}

TEST(HriCli, UnknownCommandAndFlagsAreBadInput) {
  EXPECT_EQ(run("").code, 2);
  CliRun r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown command 'frobnicate'"), std::string::npos) << r.out;
  r = run("sim --no-such-flag");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no-such-flag"), std::string::npos) << r.out;
  r = run("sim --duration abc");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(run("sim --help").code, 0);
}

TEST(HriCli, UnknownBehaviourScenarioAndBadCustomValues) {
  CliRun r = run("sim --behaviour B9 --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown behaviour 'B9'"), std::string::npos) << r.out;
  r = run("sim --scenario nowhere --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown scenario 'nowhere'"), std::string::npos) << r.out;
  r = run("sim --vmax 0.5 --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("needs both --vmax and --dmax"), std::string::npos) << r.out;
  r = run("sim --vmax 9 --dmax 0.1 --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--vmax: value 9 is not in [0, 2]"), std::string::npos) << r.out;
  r = run("sim --vmax 0 --dmax 0.1 --duration 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("v_max must be in"), std::string::npos) << r.out;
  r = run("sim --behaviour B1 --vmax 0.5 --dmax 0.1");
  EXPECT_EQ(r.code, 2);
}

TEST(HriCli, BrokenQpFileNamesTheFileAndKey) {
  const std::string dir = testing::TempDir() + "/cli_qp";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/qp-000001.json") << R"({"n":2,"m":0,"H":[1,0,0],"g":[0,0]})";
  const CliRun r = run("qp solve " + dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("qp-000001.json: key 'H': expected 4 numbers, got 3"), std::string::npos)
      << r.out;
  EXPECT_EQ(run("qp solve /nonexistent").code, 2);
}

TEST(HriCli, SimWritesReportLogPlotAndQpDump) {
  const std::string dir = testing::TempDir() + "/cli_sim";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliRun r =
      run("sim --behaviour B3 --scenario intrusion --seed 3 --duration 3 --report " + dir +
          "/r.json --log " + dir + "/l.csv --plot " + dir + "/p.png --dump-qp " + dir + "/qp");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key :
       {"behaviour", "vmax", "dmax", "d_safe_m", "min_distance_m", "collisions_while_moving",
        "joint_limit_violations", "tasks_completed", "task_time_s", "nominal_ee_speed_mps",
        "peak_ee_speed_during_avoidance_mps", "first_deviation_distance_m", "infeasible_steps",
        "mpc"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["behaviour"], "B3");
  EXPECT_EQ(j["collisions_while_moving"], 0);
  for (const char* key : {"median_ms", "p99_ms", "max_ms", "iterations_mean"}) {
    EXPECT_TRUE(j["mpc"].contains(key)) << key;
  }
  EXPECT_GT(std::filesystem::file_size(dir + "/p.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir + "/l.csv"), 1000u);
  // 3 s at 10 Hz: 30 QPs, solvable again by hri qp.
  const CliRun q = run("qp solve " + dir + "/qp --warm");
  EXPECT_NE(q.out.find("summary: 30 problems"), std::string::npos) << q.out;
}

TEST(HriCli, BehavioursListsFourPresets) {
  const CliRun r = run("behaviours");
  EXPECT_EQ(r.code, 0);
  for (const char* id : {"B1", "B2", "B3", "B4", "Reactive and cautious"}) {
    EXPECT_NE(r.out.find(id), std::string::npos) << id;
  }
}

TEST(HriCli, SimCanSeeTheHandThroughTheCameraPipeline) {
  // Camera to arm: every frame is rendered and detected; the planner only gets detections.
  const std::string dir = testing::TempDir() + "/cli_sim_camera";
  std::filesystem::create_directories(dir);
  const CliRun r =
      run("sim --behaviour B2 --perception synthetic --duration 1.5 --report " + dir + "/r.json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["camera_frames_with_hand"].get<int>(), 40);
  EXPECT_GE(j["camera_frames_detected"].get<int>(), j["camera_frames_with_hand"].get<int>() - 2);
  EXPECT_EQ(j["collisions_while_moving"], 0);
  const CliRun bad = run("sim --perception telepathy --duration 1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("unknown perception 'telepathy'"), std::string::npos) << bad.out;
}

}  // namespace
