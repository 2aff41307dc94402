// hri run end to end: the loopback bus in test time passes and writes its report; a missing
// interface is bad input naming the interface.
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

TEST(HriRun, MissingInterfaceIsBadInputNamingIt) {
  const CliRun r = run("run --bus hri-none0 --duration 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("'hri-none0'"), std::string::npos) << r.out;
}

TEST(HriRun, BadFlagsAreBadInput) {
  EXPECT_EQ(run("run").code, 2);  // --bus is required
  EXPECT_EQ(run("run --bus hri-none0 --fast").code, 2);
  EXPECT_EQ(run("run --bus loopback --behaviour B9").code, 2);
  EXPECT_EQ(run("run --bus loopback --lead-ms 500").code, 2);
  const auto slow = run("run --bus hri-none0 --plan-latency-ms 50");
  EXPECT_EQ(slow.code, 2);
  EXPECT_NE(slow.out.find("--plan-latency-ms/--plan-latency-factor need --bus loopback"),
            std::string::npos)
      << slow.out;
  EXPECT_EQ(run("run --bus loopback --plan-latency-ms -1").code, 2);
  EXPECT_EQ(run("run --bus loopback --fast --host-drop-rate nan").code, 2);
  EXPECT_EQ(run("run --bus loopback --fast --host-drop-rate 0.95").code, 2);
  EXPECT_EQ(run("run --bus hri-none0 --host-drop-rate 0.1").code, 2);
  EXPECT_EQ(run("run --bus loopback --fast --plan-resend nan").code, 2);
  EXPECT_EQ(run("run --bus loopback --fast --plan-resend 5").code, 2);
  EXPECT_EQ(run("run --bus loopback --fast --log-epoch nan").code, 2);
  const auto trace = run("run --bus loopback --fast --duration 1 --trace /nonexistent-dir/t.csv");
  EXPECT_EQ(trace.code, 2);
  EXPECT_NE(
      trace.out.find("--trace /nonexistent-dir/t.csv: folder '/nonexistent-dir' does not exist"),
      std::string::npos)
      << trace.out;
}

TEST(HriRun, LoopbackInTestTimePassesAndWritesItsReport) {
  const auto dir = std::filesystem::path(HRI_BINARY_DIR) / "test-out" / "hri-run";
  std::filesystem::create_directories(dir);
  const auto report = dir / "run.json";
  const auto log = dir / "run.log";
  const CliRun r = run("run --bus loopback --fast --scenario intrusion --duration 6 --report " +
                       report.string() + " --log " + log.string() + " --log-epoch 1700000000");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("hri run: PASS"), std::string::npos) << r.out;
  std::ifstream f(report);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["transport"], "loopback");
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["collisions_while_moving"], 0);
  EXPECT_GT(j["plans_acknowledged"].get<int>(), 40);
  EXPECT_EQ(j["plans_lost"], 0);
  EXPECT_GT(std::filesystem::file_size(log), 10000u);
  // candump -l format with the given epoch on the first frame.
  std::ifstream lf(log);
  std::string first;
  ASSERT_TRUE(std::getline(lf, first));
  EXPECT_EQ(first.rfind("(1700000000.000000) ", 0), 0u) << first;
}

// Frame loss on the plan bus: sent once (as before repeat requests), most plans never arrive
// whole and the run fails saying so; with the repeat requests (default) the same loss passes.
TEST(HriRun, LoopbackLosingPlansFailsTheVerdictAndSaysSo) {
  const auto dir = std::filesystem::path(HRI_BINARY_DIR) / "test-out" / "hri-run";
  std::filesystem::create_directories(dir);
  const auto report = dir / "lossy.json";
  const CliRun lost =
      run("run --bus loopback --fast --scenario none --duration 4 "
          "--host-drop-rate 0.1 --plan-resend 0 --report " +
          report.string());
  EXPECT_EQ(lost.code, 1) << lost.out;
  EXPECT_NE(lost.out.find("hri run: plans are being lost:"), std::string::npos) << lost.out;
  EXPECT_NE(lost.out.find("hri run: FAIL"), std::string::npos) << lost.out;
  std::ifstream f(report);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_GT(j["plans_lost"].get<int>(), j["plans_sent"].get<int>() / 2);
  EXPECT_EQ(j["plan_frames_resent"], 0);
  EXPECT_FALSE(j["passed"].get<bool>());

  const CliRun ok =
      run("run --bus loopback --fast --scenario none --duration 4 "
          "--host-drop-rate 0.1");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(ok.out.find("plans are being lost"), std::string::npos) << ok.out;
}

}  // namespace
