// hri campaign / hri sweep end to end: four shards merged give the unsharded report byte for byte
// (timing members aside), the report carries the statistics, figures are written, and bad
// shard / axis flags are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/campaign/campaign_report.hpp"
#include "support/cli_run.hpp"

namespace {

using hri::test::runCli;

std::string freshDir(const std::string& name) {
  const std::string d = testing::TempDir() + "/campaign_cli_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string comparable(const std::string& path) {
  std::ifstream in(path);
  return hri::campaign::withoutTiming(nlohmann::json::parse(in)).dump(2);
}

TEST(CampaignCli, FourShardsMergedEqualTheUnshardedRun) {
  const std::string d = freshDir("shards");
  const std::string args = "campaign --runs 10 --duration 3 --behaviours B1 B4 ";
  auto r = runCli(args + "--threads 2 --target-bound 1e-5 --report " + d + "/whole.json");
  ASSERT_LE(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("299572 runs without an unsafe one"), std::string::npos) << r.out;
  for (int k = 1; k <= 4; ++k) {
    // Shards 1 and 2 in one folder, 3 and 4 in another, with different thread counts.
    const std::string dir = d + (k <= 2 ? "/a" : "/b");
    r = runCli(args + "--threads " + std::to_string(k % 2 + 1) + " --shard " + std::to_string(k) +
               "/4 --out " + dir);
    ASSERT_EQ(r.code, 0) << r.out;
  }
  r = runCli("campaign merge " + d + "/a " + d + "/b --target-bound 1e-5 --report " + d +
             "/merged.json --figures " + d + "/fig");
  ASSERT_LE(r.code, 1) << r.out;
  EXPECT_EQ(comparable(d + "/merged.json"), comparable(d + "/whole.json"));
  std::ifstream in(d + "/merged.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["behaviours"].size(), 2u);
  const nlohmann::json& b1 = j["behaviours"][0];
  EXPECT_EQ(b1["id"], "B1");
  EXPECT_EQ(b1["runs"], 10);
  EXPECT_EQ(b1["unsafe_runs"]["runs"], 10);
  EXPECT_GT(b1["unsafe_runs"]["ci95"][1].get<double>(), 0.3);  // 10 runs bound little
  EXPECT_EQ(j["timing"]["shards"], 4);
  for (const char* f : {"/fig/campaign.png", "/fig/campaign.svg"}) {
    EXPECT_GT(std::filesystem::file_size(d + f), 5000u) << f;
  }
  // A shard missing: refused, naming it.
  std::filesystem::remove(d + "/b/campaign-shard-3-of-4.json");
  r = runCli("campaign merge " + d + "/a " + d + "/b --report " + d + "/x.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("shard 3/4 is missing"), std::string::npos) << r.out;
}

TEST(CampaignCli, SweepCellsShardedAndMerged) {
  const std::string d = freshDir("sweep");
  const std::string args = "sweep --vmax 0.4:1.0:2 --dmax 0.1:0.3:2 --runs 3 --duration 2 ";
  auto r = runCli(args + "--report " + d + "/whole.json --figures " + d + "/fig");
  ASSERT_LE(r.code, 1) << r.out;
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(runCli(args + "--shard " + std::to_string(k) + "/3 --out " + d + "/s").code, 0);
  }
  r = runCli("sweep merge " + d + "/s --report " + d + "/merged.json");
  ASSERT_LE(r.code, 1) << r.out;
  EXPECT_EQ(comparable(d + "/merged.json"), comparable(d + "/whole.json"));
  std::ifstream in(d + "/whole.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cells"].size(), 4u);
  EXPECT_EQ(j["cells"][1]["vmax"], 0.4);
  EXPECT_EQ(j["cells"][1]["dmax"], 0.3);
  for (const char* key : {"runs", "collision_while_moving_runs", "contact_runs", "min_clearance_m",
                          "task_time_per_move_s", "first_deviation_median_m",
                          "peak_over_nominal_speed_median", "infeasible_share", "timing"}) {
    EXPECT_TRUE(j["cells"][0].contains(key)) << key;
  }
  for (const char* f : {"/fig/sweep_fluency.png", "/fig/sweep_safety.svg"}) {
    EXPECT_GT(std::filesystem::file_size(d + f), 5000u) << f;
  }
}

TEST(CampaignCli, BadShardAndAxisFlagsAreBadInput) {
  auto r = runCli("campaign --runs 2 --shard 5/4 --out /tmp/x");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--shard: expected K/N"), std::string::npos) << r.out;
  r = runCli("campaign --runs 2 --shard 1/4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("need --out"), std::string::npos) << r.out;
  r = runCli("sweep --vmax 0.2:nan:3 --dmax 0.1:0.2:2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--vmax"), std::string::npos) << r.out;
  r = runCli("sweep --vmax 0.2:3:3 --dmax 0.1:0.2:2 --runs 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("v_max must be in"), std::string::npos) << r.out;
  r = runCli("sweep --vmax 0.2:0.4:2 --dmax 0.1:0.2:0 --runs 1");
  EXPECT_EQ(r.code, 2);
  r = runCli("campaign merge /nonexistent --report /tmp/x.json");
  EXPECT_EQ(r.code, 2);
  r = runCli("campaign --runs 2 --target-bound 0.9");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
