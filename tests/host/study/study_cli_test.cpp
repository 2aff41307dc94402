// hri study end to end: flags and files checked (exit 2 with the reason), plan -> database,
// simulate -> analyse -> analysis.json in the documented shape.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace {

using hri::test::runCli;

std::string fresh(const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name;
  std::filesystem::remove_all(path);
  for (const char* s : {"-wal", "-shm"}) std::filesystem::remove(path + s);
  return path;
}

TEST(StudyCli, BadFlagsAndFilesAreBadInputNamingWhatWasWrong) {
  EXPECT_EQ(runCli("study").code, 2);
  EXPECT_EQ(runCli("study plan --participants 0 --seed 1 --db x.sqlite").code, 2);
  EXPECT_EQ(runCli("study plan --participants nan --seed 1 --db x.sqlite").code, 2);
  EXPECT_EQ(runCli("study plan --participants 4 --db x.sqlite").code, 2);  // no seed
  auto r = runCli("study serve --db /nonexistent/study.sqlite");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no such study database"), std::string::npos) << r.out;
  const std::string db = fresh("cli_plan.sqlite");
  r = runCli("study plan --participants 6 --seed 2 --db " + db);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("6 participants"), std::string::npos) << r.out;
  r = runCli("study plan --participants 6 --seed 2 --db " + db);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("already holds a study"), std::string::npos) << r.out;
  r = runCli("study serve --db " + db + " --port 70000");
  EXPECT_EQ(r.code, 2);
  const std::string effects = testing::TempDir() + "/cli_effects.json";
  std::ofstream(effects) << R"({"measures": {"strong_weak": {"means": {"DN": 2}}}})";
  r = runCli("study simulate --participants 10 --seed 1 --effects " + effects + " --db " +
             fresh("cli_sim_bad.sqlite"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("measures.strong_weak: means: missing key 'DF'"), std::string::npos)
      << r.out;
  r = runCli("study simulate --participants 10 --seed 1 --effects " + effects);
  EXPECT_EQ(r.code, 2);  // neither --db nor --studies
  r = runCli("study analyse --db " + fresh("cli_empty.sqlite") + " --out " + fresh("cli_empty"));
  EXPECT_EQ(r.code, 2);
}

TEST(StudyCli, SimulatedStudyAnalysedByTheMixedModel) {
  const std::string effects = testing::TempDir() + "/cli_effects_ok.json";
  // A large velocity effect on one item, nothing else: the model must find it and only it.
  std::ofstream(effects) << R"({"measures": {
      "confident_hesitant": {"intercept": 2.4, "velocity": -0.6, "distance": 0,
                             "interaction": 0, "participant_sd": 0.5, "residual_sd": 0.4},
      "tlx_global": {"means": {"DN": 25, "DF": 25, "AN": 25, "AF": 25}, "sd": 10, "icc": 0.5}}})";
  const std::string db = fresh("cli_sim.sqlite"), out = fresh("cli_analysis");
  auto r = runCli("study simulate --participants 60 --seed 9 --effects " + effects + " --db " + db);
  ASSERT_EQ(r.code, 0) << r.out;
  r = runCli("study analyse --db " + db + " --out " + out + " --csv " + out + "-long.csv");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out + "/analysis.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& fe = j["measures"]["confident_hesitant"]["fixed_effects"];
  for (const char* term : {"Intercept", "velocity", "distance", "velocity:distance"}) {
    for (const char* k : {"estimate", "se", "p"}) EXPECT_TRUE(fe[term][k].is_number()) << term << k;
  }
  EXPECT_NEAR(fe["velocity"]["estimate"].get<double>(), -0.6,
              4 * fe["velocity"]["se"].get<double>());
  EXPECT_LT(fe["velocity"]["p"].get<double>(), 1e-6);
  EXPECT_EQ(j["measures"]["confident_hesitant"]["n_participants"], 60);
  EXPECT_EQ(j["measures"]["confident_hesitant"]["n_obs"], 240);
  EXPECT_TRUE(j["measures"].contains("tlx_weighted"));  // from the simulated pairwise choices
  EXPECT_TRUE(std::filesystem::exists(out + "/means.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/descriptives.md"));
  std::ifstream csv(out + "-long.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "participant,condition,measure,value");
}

}  // namespace
