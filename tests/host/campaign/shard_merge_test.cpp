// Shards on disk and their merge: complete and consistent sets merge into the same report as the
// unsharded records; missing, doubled or foreign shards are refused with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/campaign/campaign_report.hpp"
#include "sim/campaign/campaign_runs.hpp"
#include "sim/campaign/shard_files.hpp"

namespace hri::campaign {
namespace {

CampaignSpec smallSpec() {
  CampaignSpec s;
  s.kind = "sweep";
  s.groups = {{"v0.5_d0.1", "custom", 0.5, 0.1},
              {"v0.5_d0.2", "custom", 0.5, 0.2},
              {"v1_d0.1", "custom", 1.0, 0.1}};
  s.runs_per_group = 7;
  s.duration_s = 2;
  s.vmax_axis = {0.5, 1.0};
  s.dmax_axis = {0.1, 0.2};
  return s;
}

// A made-up record of run (g, i): varied enough that ordering mistakes change sums and medians.
RunRecord fakeRecord(int g, int i) {
  RunRecord r;
  r.group = g;
  r.run = i;
  r.seed = 1000u + i;
  r.scenario = i % 2 ? "hover" : "pass-by";
  r.collision_substeps_while_moving = (g == 2 && i == 3) ? 2 : 0;
  r.contact_substeps_at_rest = i % 3;
  r.plans = 80;
  r.infeasible_steps = (7 * i + g) % 11;
  r.moves = 1 + (i + g) % 3;
  r.task_time_per_move_s = 1.0 / 3.0 + 0.1 * i + 0.01 * g;
  r.min_clearance_m = i == 5 ? INFINITY : 0.3 - 0.07 * i + 0.001 * g;
  r.first_deviation_m = i % 4 == 0 ? -1.0 : 0.1 * i;
  r.peak_over_nominal_speed = i % 2 ? 0.1 * (i + g) : -1.0;
  r.mpc_p99_ms = 0.5 + i;
  return r;
}

std::vector<RunRecord> allRecords(const CampaignSpec& s) {
  std::vector<RunRecord> v;
  for (int g = 0; g < static_cast<int>(s.groups.size()); ++g) {
    for (int i = 0; i < s.runs_per_group; ++i) v.push_back(fakeRecord(g, i));
  }
  return v;
}

// Writes shard k/n of the fake campaign, the runs this shard owns by the global-index rule.
void writeShard(const std::string& dir, const CampaignSpec& s, int k, int n) {
  std::vector<RunRecord> mine;
  for (const RunRecord& r : allRecords(s)) {
    if ((r.group * s.runs_per_group + r.run) % n == k - 1) mine.push_back(r);
  }
  ASSERT_EQ(writeShardFile(dir, s, {k, n}, mine, 1.5 * k), "");
}

std::string freshDir(const std::string& name) {
  const std::string d = testing::TempDir() + "/shard_merge_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(Shard, ParsesKOfN) {
  Shard s;
  std::string e;
  ASSERT_TRUE(parseShard("3/4", s, e));
  EXPECT_EQ(s.k, 3);
  EXPECT_EQ(s.n, 4);
  for (const char* bad : {"0/4", "5/4", "4", "a/b", "1/0", "-1/3", "1/4x", ""}) {
    EXPECT_FALSE(parseShard(bad, s, e)) << bad;
    EXPECT_NE(e.find("--shard"), std::string::npos);
  }
}

TEST(ShardMerge, FourShardsGiveTheUnshardedReport) {
  const CampaignSpec s = smallSpec();
  const std::string a = freshDir("a"), b = freshDir("b");
  writeShard(a, s, 1, 4);
  writeShard(b, s, 2, 4);
  writeShard(a, s, 3, 4);
  writeShard(b, s, 4, 4);
  MergedShards m;
  std::string e;
  ASSERT_TRUE(mergeShards({b, a}, "sweep", m, e)) << e;
  EXPECT_EQ(m.shards, 4);
  EXPECT_DOUBLE_EQ(m.wall_s_sum, 1.5 * (1 + 2 + 3 + 4));
  const nlohmann::json merged = withoutTiming(buildReport(m.spec, m.records, 1e-4));
  const nlohmann::json direct = withoutTiming(buildReport(s, allRecords(s), 1e-4));
  EXPECT_EQ(merged.dump(2), direct.dump(2));
  // The report counts what the records hold: group 2 has the one unsafe run, all have contacts.
  const nlohmann::json& cells = direct["cells"];
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[2]["unsafe_runs"]["count"], 1);
  EXPECT_EQ(cells[0]["unsafe_runs"]["count"], 0);
  EXPECT_EQ(cells[2]["unsafe_run_list"][0]["seed"], 1003);
  EXPECT_EQ(cells[0]["contact_runs"]["count"], 4);  // runs 1, 2, 4, 5 of 7
  EXPECT_EQ(cells[0]["runs_with_deviation"], 5);
  EXPECT_EQ(cells[0]["more_runs_for_target_bound"], 29956 - 7);
  EXPECT_TRUE(cells[2]["more_runs_for_target_bound"].is_null());
}

TEST(ShardMerge, RefusesIncompleteDoubledOrForeignShards) {
  const CampaignSpec s = smallSpec();
  MergedShards m;
  std::string e;
  const std::string missing = freshDir("missing");
  writeShard(missing, s, 1, 3);
  writeShard(missing, s, 3, 3);
  EXPECT_FALSE(mergeShards({missing}, "sweep", m, e));
  EXPECT_NE(e.find("shard 2/3 is missing"), std::string::npos) << e;

  const std::string twice = freshDir("twice");
  writeShard(twice, s, 1, 2);
  writeShard(twice, s, 2, 2);
  EXPECT_FALSE(mergeShards({twice, twice}, "sweep", m, e));
  EXPECT_NE(e.find("given twice"), std::string::npos) << e;

  const std::string mixed = freshDir("mixed");
  writeShard(mixed, s, 1, 2);
  CampaignSpec other = s;
  other.duration_s = 3;
  writeShard(mixed, other, 2, 2);
  EXPECT_FALSE(mergeShards({mixed}, "sweep", m, e));
  EXPECT_NE(e.find("different campaign"), std::string::npos) << e;

  const std::string wrong_n = freshDir("wrong_n");
  writeShard(wrong_n, s, 1, 2);
  writeShard(wrong_n, s, 2, 3);
  EXPECT_FALSE(mergeShards({wrong_n}, "sweep", m, e));
  EXPECT_NE(e.find("does not fit"), std::string::npos) << e;

  EXPECT_FALSE(mergeShards({freshDir("empty")}, "sweep", m, e));
  const std::string broken = freshDir("broken");
  std::filesystem::create_directories(broken);
  std::ofstream(broken + "/sweep-shard-1-of-1.json") << "{\"spec\": 3";
  EXPECT_FALSE(mergeShards({broken}, "sweep", m, e));
  EXPECT_NE(e.find("sweep-shard-1-of-1.json"), std::string::npos) << e;
}

TEST(CampaignReport, TimingIsTheOnlyPartLeftOut) {
  nlohmann::json j = {{"a", 1}, {"timing", 2}, {"b", {{"timing", {1, 2}}, {"c", 3}}}};
  EXPECT_EQ(withoutTiming(j).dump(), R"({"a":1,"b":{"c":3}})");
}

// The drives' feed-forward travels with the spec (shards run the same plant), a spec written
// before it existed ran PI-only drives, and an unknown value is refused on load.
TEST(CampaignSpec, DriveFeedforwardRoundTripsDefaultsForOldSpecsAndIsChecked) {
  CampaignSpec s = smallSpec();
  s.drive_feedforward = "command";
  CampaignSpec back;
  std::string error;
  ASSERT_TRUE(specFromJson(specJson(s), back, error)) << error;
  EXPECT_EQ(back.drive_feedforward, "command");
  nlohmann::json old = specJson(s);
  old.erase("drive_feedforward");
  ASSERT_TRUE(specFromJson(old, back, error)) << error;
  EXPECT_EQ(back.drive_feedforward, "none");
  nlohmann::json bad = specJson(s);
  bad["drive_feedforward"] = "fast";
  EXPECT_FALSE(specFromJson(bad, back, error));
  EXPECT_NE(error.find("drive_feedforward 'fast'"), std::string::npos) << error;
}

}  // namespace
}  // namespace hri::campaign
