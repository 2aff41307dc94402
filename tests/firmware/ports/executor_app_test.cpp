#include "firmware/ports/linux/executor_app.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hil/loopback/loopback_app.hpp"

namespace hri::firmware::linux_port {
namespace {

struct Result {
  int code;
  std::string out, err;
};

Result run(int (*main_fn)(int, char**), std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = main_fn(static_cast<int>(argv.size()), argv.data());
  Result r{code, testing::internal::GetCapturedStdout(), testing::internal::GetCapturedStderr()};
  return r;
}
Result executor(std::vector<std::string> args) {
  return run(runExecutorMain, std::move(args));
}
Result loopback(std::vector<std::string> args) {
  return run(hil::runLoopbackMain, std::move(args));
}

// Exit 2 and a message on stderr that contains `what`.
void expectBadInput(const Result& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << "stderr: " << r.err;
}

TEST(ExecutorApp, SocketCanModeFailsCleanlyWithoutAnInterface) {
  const Result r =
      executor({"--host-bus", "hri-none0", "--arm-bus", "hri-none0", "--duration", "0.1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("hri-executor: host bus: "), std::string::npos) << r.err;
}

TEST(ExecutorApp, HelpListsTheFlags) {
  const Result r = executor({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* flag : {"--host-bus IF", "--arm-bus IF", "--rate HZ", "--config FILE", "--fd",
                           "--duration S", "--rt-priority P", "--no-mlock"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag << " missing in\n" << r.out;
  }
}

TEST(ExecutorApp, BadFlagsAreBadInputNamingTheFlag) {
  expectBadInput(executor({}), "give --host-bus IF and --arm-bus IF");
  expectBadInput(executor({"--host-bus", "can0"}), "give --host-bus IF and --arm-bus IF");
  expectBadInput(executor({"--speed", "3"}), "unknown flag '--speed'");
  expectBadInput(executor({"--speed=3"}), "unknown flag '--speed'");
  expectBadInput(executor({"can0"}), "unexpected argument 'can0'");
  expectBadInput(executor({"--host-bus"}), "--host-bus needs a value (IF)");
  expectBadInput(executor({"--host-bus", "--arm-bus", "can0"}), "--host-bus needs a value");
  expectBadInput(executor({"--rate", "fast", "--host-bus", "a", "--arm-bus", "a"}),
                 "--rate: 'fast' is not a number");
  expectBadInput(executor({"--rate", "-5"}), "--rate: -5 is out of range [1, 10000]");
  expectBadInput(executor({"--rate=nan"}), "--rate: 'nan' is not a number");
  expectBadInput(executor({"--rt-priority", "2.5"}), "--rt-priority: '2.5' is not an integer");
  expectBadInput(executor({"--rt-priority", "100"}), "--rt-priority: 100 is out of range [0, 99]");
  expectBadInput(executor({"--host-bus", "an-interface-name-too-long"}),
                 "--host-bus: 'an-interface-name-too-long' is longer than 15 characters");
  expectBadInput(executor({"--fd=yes"}), "--fd takes no value");
  expectBadInput(executor({"--rate", "100", "--rate", "200"}), "--rate given more than once");
  expectBadInput(executor({"--bus", "loopback"}),
                 "--bus: the in-process loopback mode is the "
                 "program hri-executor-loopback");
  expectBadInput(executor({"--host-bus", "a", "--arm-bus", "a", "--config", "/nonexistent.conf"}),
                 "cannot read config file '/nonexistent.conf'");
}

TEST(ExecutorApp, ValuesAfterEqualsSignsAreAccepted) {
  // Parsed fine, then fails on the missing interface (exit 1), not on the flags (exit 2).
  const Result r = executor({"--host-bus=hri-none0", "--arm-bus=hri-none0", "--rate=100",
                             "--rt-priority=0", "--no-mlock", "--duration=0.1"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("host bus: "), std::string::npos) << r.err;
}

TEST(ExecutorLoopbackApp, RunsTheClosedLoopInRealTime) {
  const Result r = loopback({"--duration", "0.5", "--rt-priority", "0", "--no-mlock"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("hri-executor-loopback: rate 250 Hz, cycles 125"), std::string::npos)
      << r.out;
}

TEST(ExecutorLoopbackApp, BadFlagsAreBadInput) {
  expectBadInput(loopback({"--rate", "-5"}), "--rate: -5 is out of range");
  expectBadInput(loopback({"--host-bus", "can0"}), "unknown flag '--host-bus'");
  expectBadInput(loopback({"--config", "/nonexistent.conf"}),
                 "cannot read config file '/nonexistent.conf'");
  expectBadInput(loopback({"--duration"}), "--duration needs a value (S)");
}

}  // namespace
}  // namespace hri::firmware::linux_port
