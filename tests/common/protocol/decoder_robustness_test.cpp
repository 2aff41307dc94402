// Deterministic random-bytes test of every decoder (runs under gcc and ASan); the libFuzzer target
// protocol_fuzz.cpp does the same with coverage guidance under clang.
#include <hri/protocol/canopen.hpp>
#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/plan_codec.hpp>

#include <random>

#include <gtest/gtest.h>

#include "protocol/fuzz_one_frame.hpp"

namespace hri::protocol {
namespace {

TEST(DecoderRobustness, RandomFramesNeverCrashAndNeverYieldAnInvalidPlan) {
  std::mt19937 rng(2024);
  PlanReassembler r;
  int completes = 0;
  for (int i = 0; i < 200000; ++i) {
    std::uint8_t bytes[70];
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    // Bias toward plan ids so that the reassembler's deeper paths are reached.
    if (i % 2 == 0) bytes[0] = 0xC0 | (bytes[0] & 0x3F), bytes[1] = 0x04;
    completes += fuzzOneFrame(r, bytes, sizeof bytes, /*seal=*/i % 4 == 0);
  }
  EXPECT_EQ(completes, 0);  // random bytes never pass CRC-8 x n + CRC-16
  EXPECT_GT(r.counters().crc_errors, 1000u);
  // Sealed frames got past the CRC-8 into slots, counters and header checks.
  EXPECT_GT(r.counters().format_errors + r.counters().payload_errors + r.counters().abandoned,
            100u);
}

}  // namespace
}  // namespace hri::protocol
