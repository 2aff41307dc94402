// hri --behaviours FILE <command> end to end: the presets of a user's file are the ones every
// command uses, and a bad file or flag exits 2 naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_run.hpp"

namespace {

using hri::test::runCli;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/behaviours_file_test_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string presets(const std::string& b1_vmax) {
  return "[mapping]\njoint_speed_per_ee_speed = 1.5\nd_safe_per_d_max = 1.0\n"
         "[behaviour.B1]\nname = \"Reactive and cautious\"\nv_max = " +
         b1_vmax +
         "\nd_max = 0.06\n"
         "[behaviour.B5]\nname = \"Slow and distant\"\nv_max = 0.2\nd_max = 0.3\n";
}

TEST(BehavioursFile, ItsPresetsReplaceTheBuiltInOnes) {
  const std::string f = writeFile("good.toml", presets("0.35"));
  auto r = runCli("--behaviours " + f + " behaviours");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("presets: " + f), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("B5   Slow and distant"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("B4 "), std::string::npos) << r.out;  // only the file's presets
  // The simulation runs the file's preset.
  r = runCli("--behaviours=" + f + " sim --behaviour B5 --scenario none --duration 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("0.20 / 0.30 / 0.300"), std::string::npos) << r.out;
  r = runCli("behaviours");
  EXPECT_NE(r.out.find("presets: built-in"), std::string::npos) << r.out;
}

TEST(BehavioursFile, BadValuesExit2NamingTheFileAndKey) {
  for (const char* bad : {"-0.35", "nan", "inf", "3.0", "\"fast\""}) {
    const std::string f = writeFile("bad.toml", presets(bad));
    const auto r = runCli("--behaviours " + f + " behaviours");
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find(f), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("v_max"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("B1"), std::string::npos) << r.out;
  }
  const std::string syntax = writeFile("syntax.toml", "[behaviour.B1\nv_max = 1\n");
  auto r = runCli("--behaviours " + syntax + " sim");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("line 1"), std::string::npos) << r.out;
}

TEST(BehavioursFile, BadFlagOrFileExits2) {
  auto r = runCli("--behaviours /nonexistent/b.toml behaviours");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/b.toml"), std::string::npos) << r.out;
  r = runCli("--behaviours");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--behaviours needs a file"), std::string::npos) << r.out;
  const std::string f = writeFile("twice.toml", presets("0.35"));
  r = runCli("--behaviours " + f + " --behaviours " + f + " behaviours");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("given twice"), std::string::npos) << r.out;
  // Size checked before reading: a 2 MiB file is refused without being parsed.
  const std::string big = writeFile("big.toml", std::string(2 << 20, '#'));
  r = runCli("--behaviours " + big + " behaviours");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("at most 1048576"), std::string::npos) << r.out;
  r = runCli("--behaviours " + testing::TempDir() + " behaviours");
  EXPECT_EQ(r.code, 2) << r.out;
  // After the command it is a mistake, said as such; campaign's own --behaviours (preset ids)
  // still reaches campaign.
  r = runCli("sim --behaviours " + f);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("goes before the command: hri --behaviours FILE sim"), std::string::npos)
      << r.out;
  r = runCli("--behaviours " + f + " campaign --runs 1 --duration 1 --behaviours B4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown preset 'B4'"), std::string::npos) << r.out;
}

}  // namespace
