#include "ports/linux/executor_config.hpp"

#include <gtest/gtest.h>

namespace hri::firmware::linux_port {
namespace {

TEST(ExecutorConfig, ParsesKnownKeysWithComments) {
  ExecutorFileConfig c;
  std::string error;
  ASSERT_TRUE(
      parseExecutorConfig("# executor\nrate_hz = 500\nvelocity_scale=0.5  # half\n"
                          "plan_timeout_ms = 250\nfirst_node = 11\n",
                          c, &error))
      << error;
  EXPECT_EQ(c.rate_hz, 500);
  EXPECT_EQ(c.node.executor.velocity_scale, 0.5);
  EXPECT_EQ(c.node.executor.plan_timeout_us, 250000u);
  EXPECT_EQ(c.node.drives.first_node, 11);
}

TEST(ExecutorConfig, NamesTheBadLine) {
  ExecutorFileConfig c;
  std::string error;
  EXPECT_FALSE(parseExecutorConfig("rate_hz = 250\nspeed = 3\n", c, &error));
  EXPECT_EQ(error, "line 2: unknown key 'speed'");
  EXPECT_FALSE(parseExecutorConfig("rate_hz = fast\n", c, &error));
  EXPECT_EQ(error, "line 1: value of 'rate_hz' is not a finite number: 'fast'");
  EXPECT_FALSE(parseExecutorConfig("velocity_scale = 1.5\n", c, &error));
  EXPECT_EQ(error, "line 1: velocity_scale must be in (0, 1]");
  EXPECT_FALSE(parseExecutorConfig("rate_hz = nan\n", c, &error));
  EXPECT_FALSE(parseExecutorConfig("just words\n", c, &error));
  EXPECT_EQ(error, "line 1: expected 'key = value'");
  EXPECT_EQ(c.rate_hz, 250);  // untouched by failed parses
}

TEST(ExecutorConfig, MissingFileIsAClearError) {
  ExecutorFileConfig c;
  std::string error;
  EXPECT_FALSE(loadExecutorConfig("/nonexistent/executor.conf", c, &error));
  EXPECT_EQ(error, "cannot read config file '/nonexistent/executor.conf'");
}

}  // namespace
}  // namespace hri::firmware::linux_port
