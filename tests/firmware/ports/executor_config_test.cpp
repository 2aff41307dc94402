#include "firmware/ports/linux/executor_config.hpp"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace hri::firmware::linux_port {
namespace {

TEST(ExecutorConfig, ParsesKnownKeysWithComments) {
  ExecutorFileConfig c;
  char error[512] = {};
  ASSERT_TRUE(
      parseExecutorConfig("# executor\nrate_hz = 500\nvelocity_scale=0.5  # half\n"
                          "plan_timeout_ms = 250\nfirst_node = 17\n",
                          c, error, sizeof error))
      << error;
  EXPECT_EQ(c.rate_hz, 500);
  EXPECT_EQ(c.node.executor.velocity_scale, 0.5);
  EXPECT_EQ(c.node.executor.plan_timeout_us, 250000u);
  EXPECT_EQ(c.node.drives.first_node, 17);
}

// Drives on the executor's own node 0x10 would answer to its frames; the executor sends nothing.
TEST(ExecutorConfig, DriveNodesMustNotIncludeTheExecutorNode) {
  ExecutorFileConfig c;
  char error[512] = {};
  for (const char* first : {"first_node = 10\n", "first_node = 11\n", "first_node = 16\n"}) {
    EXPECT_FALSE(parseExecutorConfig(first, c, error, sizeof error)) << first;
    EXPECT_NE(std::string(error).find("would include the executor's node 0x10"), std::string::npos)
        << error;
  }
  EXPECT_TRUE(parseExecutorConfig("first_node = 9\n", c, error, sizeof error)) << error;
  EXPECT_TRUE(parseExecutorConfig("first_node = 17\n", c, error, sizeof error)) << error;
}

TEST(ExecutorConfig, EmcyInhibitTimeIn100MicrosecondUnits) {
  ExecutorFileConfig c;
  EXPECT_EQ(c.node.emcy.inhibit_100us, 1000);  // default 100 ms
  char error[512] = {};
  ASSERT_TRUE(parseExecutorConfig("emcy_inhibit_100us = 250\n", c, error, sizeof error)) << error;
  EXPECT_EQ(c.node.emcy.inhibit_100us, 250);
  EXPECT_FALSE(parseExecutorConfig("emcy_inhibit_100us = 70000\n", c, error, sizeof error));
  EXPECT_FALSE(parseExecutorConfig("emcy_inhibit_100us = 1.5\n", c, error, sizeof error));
  EXPECT_NE(std::string(error).find("emcy_inhibit_100us"), std::string::npos) << error;
}

TEST(ExecutorConfig, NamesTheBadLine) {
  ExecutorFileConfig c;
  char error[512] = {};
  EXPECT_FALSE(parseExecutorConfig("rate_hz = 250\nspeed = 3\n", c, error, sizeof error));
  EXPECT_STREQ(error, "line 2: unknown key 'speed'");
  EXPECT_FALSE(parseExecutorConfig("rate_hz = fast\n", c, error, sizeof error));
  EXPECT_STREQ(error, "line 1: value of 'rate_hz' is not a finite number: 'fast'");
  EXPECT_FALSE(parseExecutorConfig("velocity_scale = 1.5\n", c, error, sizeof error));
  EXPECT_STREQ(error, "line 1: velocity_scale must be in (0, 1]");
  EXPECT_FALSE(parseExecutorConfig("rate_hz = nan\n", c, error, sizeof error));
  EXPECT_FALSE(parseExecutorConfig("just words\n", c, error, sizeof error));
  EXPECT_STREQ(error, "line 1: expected 'key = value'");
  EXPECT_EQ(c.rate_hz, 250);  // untouched by failed parses
}

TEST(ExecutorConfig, MissingFileIsAClearError) {
  ExecutorFileConfig c;
  char error[512] = {};
  EXPECT_FALSE(loadExecutorConfig("/nonexistent/executor.conf", c, error, sizeof error));
  EXPECT_STREQ(error, "cannot read config file '/nonexistent/executor.conf'");
}

TEST(ExecutorConfig, LongLinesAndOversizedOrBinaryFilesAreErrors) {
  ExecutorFileConfig c;
  char error[512] = {};
  const std::string long_line = "rate_hz = " + std::string(kMaxConfigLineChars, '1') + "\n";
  EXPECT_FALSE(parseExecutorConfig(("# ok\n" + long_line).c_str(), c, error, sizeof error));
  EXPECT_EQ(std::string(error), "line 2: longer than 255 characters");

  const std::string dir = HRI_BINARY_DIR;
  const std::string big = dir + "/executor_config_big.conf";
  std::FILE* f = std::fopen(big.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  for (std::size_t i = 0; i <= kMaxConfigFileBytes / 16; ++i) std::fputs("rate_hz = 250  \n", f);
  std::fclose(f);
  EXPECT_FALSE(loadExecutorConfig(big.c_str(), c, error, sizeof error));
  EXPECT_EQ(std::string(error), big + ": larger than 8192 bytes");

  const std::string bin = dir + "/executor_config_nul.conf";
  f = std::fopen(bin.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite("rate_hz = 250\n\0x", 1, 16, f);
  std::fclose(f);
  EXPECT_FALSE(loadExecutorConfig(bin.c_str(), c, error, sizeof error));
  EXPECT_EQ(std::string(error), bin + ": not a text file (NUL byte)");

  const std::string good = dir + "/executor_config_good.conf";
  f = std::fopen(good.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("rate_hz = 100\nheartbeat_consumer_ms = 1000", f);  // no final newline
  std::fclose(f);
  ASSERT_TRUE(loadExecutorConfig(good.c_str(), c, error, sizeof error)) << error;
  EXPECT_EQ(c.rate_hz, 100);
  EXPECT_EQ(c.node.drives.heartbeat_consumer_us, 1000000u);
}

}  // namespace
}  // namespace hri::firmware::linux_port
