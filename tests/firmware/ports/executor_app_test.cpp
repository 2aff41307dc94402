#include "ports/linux/executor_app.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hri::firmware::linux_port {
namespace {

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "hri-executor");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return runExecutorMain(static_cast<int>(argv.size()), argv.data());
}

TEST(ExecutorApp, LoopbackModeRunsTheClosedLoopInRealTime) {
  EXPECT_EQ(run({"--bus", "loopback", "--duration", "0.5", "--rt-priority", "0", "--no-mlock"}), 0);
}

TEST(ExecutorApp, SocketCanModeFailsCleanlyWithoutAnInterface) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run({"--host-bus", "hri-none0", "--arm-bus", "hri-none0", "--duration", "0.1"}), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("hri-executor: host bus: "), std::string::npos) << err;
}

TEST(ExecutorApp, BadFlagsAreBadInput) {
  EXPECT_EQ(run({}), 2);
  EXPECT_EQ(run({"--bus", "loopback", "--rate", "-5"}), 2);
  EXPECT_EQ(run({"--bus", "carrier-pigeon"}), 2);
  EXPECT_EQ(run({"--bus", "loopback", "--host-bus", "can0"}), 2);
  EXPECT_EQ(run({"--bus", "loopback", "--config", "/nonexistent.conf"}), 2);
}

}  // namespace
}  // namespace hri::firmware::linux_port
