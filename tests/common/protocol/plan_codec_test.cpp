#include <hri/protocol/plan_codec.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

namespace hri::protocol {
namespace {

// A small plan whose bytes were computed independently (Python struct + CRC code).
JointPlan goldenPlan() {
  JointPlan p;
  p.id = 7;
  p.start_time_us = 1000000;
  p.dt_us = 100000;
  p.steps = 1;
  p.q0[0] = 0.5;
  p.u[0][0] = 1.0;
  p.u[0][1] = -2.0;
  return p;
}

JointPlan randomRestEndingPlan(std::mt19937& rng, int steps) {
  std::uniform_real_distribution<double> q(-2.0, 2.0), v(-1.0, 1.0);
  JointPlan p;
  p.id = rng();
  p.start_time_us = 123456789012ull;
  p.dt_us = 100000;
  p.steps = static_cast<std::uint8_t>(steps);
  for (int j = 0; j < kNumJoints; ++j) {
    p.q0[j] = q(rng);
    p.qd0[j] = v(rng);
  }
  JointVector vel = p.qd0;
  for (int k = 0; k < steps - 1; ++k) {
    for (int j = 0; j < kNumJoints; ++j) p.u[k][j] = v(rng) * 3.0;
    vel += p.u[k] * 0.1;
  }
  p.u[steps - 1] = -vel / 0.1;  // ends at rest
  return p;
}

std::string hex(const CanFrame& f) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < f.len; ++i) {
    s += d[f.data[i] >> 4];
    s += d[f.data[i] & 15];
  }
  return s;
}

TEST(PlanCodec, GoldenClassicFrames) {
  PlanFrames frames;
  ASSERT_EQ(encodePlan(goldenPlan(), FrameFormat::kClassic, 0x10, frames), EncodeStatus::kOk);
  ASSERT_EQ(frames.count, 15u);  // 90 payload bytes / 6
  EXPECT_EQ(frames.frames[0].id, 0x4C0u);
  EXPECT_EQ(hex(frames.frames[0]), "f410010107000000");
  EXPECT_EQ(frames.frames[1].id, 0x4C1u);
  EXPECT_EQ(hex(frames.frames[1]), "671140420f000000");
  EXPECT_EQ(frames.frames[14].id, 0x4CEu);
  EXPECT_EQ(hex(frames.frames[14]), "851e00000000b670");
}

TEST(PlanCodec, PayloadSizesMatchTheDocumentedLayout) {
  EXPECT_EQ(planPayloadBytes(10), 216u);
  EXPECT_EQ(planFrameCount(10, FrameFormat::kClassic), 36u);
  EXPECT_EQ(planFrameCount(20, FrameFormat::kClassic), 60u);
  EXPECT_EQ(planFrameCount(10, FrameFormat::kFd), 4u);
  EXPECT_LE(planFrameCount(kMaxPlanSteps, FrameFormat::kClassic), kMaxPlanFrames);
}

class RoundTrip : public ::testing::TestWithParam<FrameFormat> {};

TEST_P(RoundTrip, ReassembledPlanEqualsTheQuantisedPlanAndStillEndsAtRest) {
  std::mt19937 rng(42);
  for (int steps : {1, 5, 10, 20}) {
    const JointPlan p = randomRestEndingPlan(rng, steps);
    PlanFrames frames;
    JointPlan sent;
    ASSERT_EQ(encodePlan(p, GetParam(), 200, frames, &sent), EncodeStatus::kOk);
    PlanReassembler r;
    PlanReassembler::Result res = PlanReassembler::Result::kPending;
    for (std::size_t i = 0; i < frames.count; ++i) {
      res = r.accept(frames.frames[i]);
      if (i + 1 < frames.count) {
        EXPECT_EQ(res, PlanReassembler::Result::kPending);
      }
    }
    ASSERT_EQ(res, PlanReassembler::Result::kComplete);
    const JointPlan& got = r.plan();
    EXPECT_EQ(got.id, p.id);
    EXPECT_EQ(got.start_time_us, p.start_time_us);
    EXPECT_EQ(got.dt_us, p.dt_us);
    EXPECT_EQ(got.steps, p.steps);
    EXPECT_TRUE(got.q0 == sent.q0);
    EXPECT_TRUE(got.qd0 == sent.qd0);
    for (int k = 0; k < steps; ++k) EXPECT_TRUE(got.u[k] == sent.u[k]) << k;
    EXPECT_LE((got.q0 - p.q0).cwiseAbs().maxCoeff(), 0.5e-6 + 1e-12);
    // Error feedback keeps the rebuilt velocities within half an LSB·dt of the exact ones.
    PlanTrajectory exact{p, {}, {}}, rebuilt{got, {}, {}};
    exact.rebuild();
    rebuilt.rebuild();
    for (int k = 0; k <= steps; ++k) {
      EXPECT_LE((exact.qd_k[k] - rebuilt.qd_k[k]).cwiseAbs().maxCoeff(), 0.5e-3 * 0.1 + 1e-6);
    }
    EXPECT_LE(rebuilt.endVelocity().cwiseAbs().maxCoeff(), 1e-4);
  }
}

TEST_P(RoundTrip, ReorderedAndDuplicatedFramesStillGiveOnePlan) {
  std::mt19937 rng(7);
  const JointPlan p = randomRestEndingPlan(rng, 10);
  PlanFrames frames;
  ASSERT_EQ(encodePlan(p, GetParam(), 3, frames), EncodeStatus::kOk);
  std::vector<CanFrame> order(frames.frames.begin(), frames.frames.begin() + frames.count);
  order.insert(order.end(), order.begin(), order.end());  // every frame twice
  std::shuffle(order.begin(), order.end(), rng);
  PlanReassembler r;
  int completes = 0;
  for (const CanFrame& f : order) completes += r.accept(f) == PlanReassembler::Result::kComplete;
  EXPECT_EQ(completes, 1);
  EXPECT_EQ(r.plan().id, p.id);
  EXPECT_EQ(r.counters().duplicates, frames.count);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(FrameFormat::kClassic, FrameFormat::kFd));

TEST(PlanCodec, MissingFrameMeansNoPlan) {
  PlanFrames frames;
  ASSERT_EQ(encodePlan(goldenPlan(), FrameFormat::kClassic, 0, frames), EncodeStatus::kOk);
  for (std::size_t skip = 0; skip < frames.count; ++skip) {
    PlanReassembler r;
    for (std::size_t i = 0; i < frames.count; ++i) {
      if (i != skip) {
        EXPECT_NE(r.accept(frames.frames[i]), PlanReassembler::Result::kComplete);
      }
    }
  }
}

// What the executor's transfer report is built from: the newest transmission's frames.
TEST(PlanCodec, NewestTransferSaysWhichFramesAreHere) {
  JointPlan p = goldenPlan();
  p.steps = 10;
  PlanFrames a, b;
  ASSERT_EQ(encodePlan(p, FrameFormat::kClassic, 0, a), EncodeStatus::kOk);
  p.id = 8;
  ASSERT_EQ(encodePlan(p, FrameFormat::kClassic, 36, b), EncodeStatus::kOk);
  ASSERT_EQ(a.count, 36u);
  PlanReassembler r;
  EXPECT_FALSE(r.newestTransfer().valid);
  for (std::size_t i = 1; i < a.count; ++i) r.accept(a.frames[i]);
  PlanReassembler::TransferView v = r.newestTransfer();
  ASSERT_TRUE(v.valid);
  EXPECT_FALSE(v.done);
  EXPECT_EQ(v.base, 0);
  EXPECT_EQ(v.frames, 0);  // header not here: length unknown
  EXPECT_EQ(v.received, ((std::uint64_t{1} << 36) - 1) & ~std::uint64_t{1});
  const std::uint32_t g = v.generation;
  ASSERT_EQ(r.accept(a.frames[0]), PlanReassembler::Result::kComplete);
  v = r.newestTransfer();
  EXPECT_TRUE(v.done);
  EXPECT_EQ(v.frames, 36);
  EXPECT_EQ(v.generation, g);
  r.accept(b.frames[3]);  // the next plan starts: it is the newest now
  v = r.newestTransfer();
  EXPECT_FALSE(v.done);
  EXPECT_EQ(v.base, 36);
  EXPECT_NE(v.generation, g);
  EXPECT_EQ(v.received, std::uint64_t{1} << 3);
}

TEST(PlanCodec, CorruptedBitIsRejectedByTheFrameCrc) {
  PlanFrames frames;
  ASSERT_EQ(encodePlan(goldenPlan(), FrameFormat::kClassic, 0, frames), EncodeStatus::kOk);
  for (int bit = 8; bit < 64; ++bit) {  // every bit but the CRC byte itself, frame 1
    PlanReassembler r;
    CanFrame bad = frames.frames[1];
    bad.data[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    EXPECT_EQ(r.accept(bad), PlanReassembler::Result::kRejected) << bit;
    EXPECT_EQ(r.counters().crc_errors, 1u);
  }
}

TEST(PlanCodec, WrongCounterIsNotMixedIntoThePlan) {
  PlanFrames frames;
  ASSERT_EQ(encodePlan(goldenPlan(), FrameFormat::kClassic, 50, frames), EncodeStatus::kOk);
  PlanReassembler r;
  for (std::size_t i = 0; i < frames.count; ++i) {
    CanFrame f = frames.frames[i];
    if (i == 4) {  // a frame from another transmission: counter off by one, CRC re-sealed
      f.data[1] = static_cast<std::uint8_t>(f.data[1] + 1);
      sealFrame(f);
    }
    EXPECT_NE(r.accept(f), PlanReassembler::Result::kComplete) << i;
  }
}

TEST(PlanCodec, CorruptedPayloadWithValidFrameCrcIsCaughtByTheCrc16) {
  PlanFrames frames;
  ASSERT_EQ(encodePlan(goldenPlan(), FrameFormat::kClassic, 0, frames), EncodeStatus::kOk);
  frames.frames[5].data[4] ^= 0x01;
  sealFrame(frames.frames[5]);  // the frame CRC is fine, the plan is not
  PlanReassembler r;
  PlanReassembler::Result res = PlanReassembler::Result::kPending;
  for (std::size_t i = 0; i < frames.count; ++i) res = r.accept(frames.frames[i]);
  EXPECT_EQ(res, PlanReassembler::Result::kRejected);
  EXPECT_EQ(r.lastDecodeStatus(), DecodeStatus::kBadCrc);
}

TEST(PlanCodec, EncoderRefusesWhatItCannotRepresent) {
  PlanFrames frames;
  JointPlan p = goldenPlan();
  p.u[0][3] = NAN;
  EXPECT_EQ(encodePlan(p, FrameFormat::kClassic, 0, frames), EncodeStatus::kNotFinite);
  p = goldenPlan();
  p.u[0][3] = 40.0;  // > 32.767 rad/s^2
  EXPECT_EQ(encodePlan(p, FrameFormat::kClassic, 0, frames), EncodeStatus::kOutOfRange);
  p = goldenPlan();
  p.steps = 21;
  EXPECT_EQ(encodePlan(p, FrameFormat::kClassic, 0, frames), EncodeStatus::kBadShape);
  p.steps = 0;
  EXPECT_EQ(encodePlan(p, FrameFormat::kClassic, 0, frames), EncodeStatus::kBadShape);
}

TEST(PlanCodec, DeserializerRejectsBadHeaders) {
  std::uint8_t buf[kMaxPlanPayload];
  std::size_t len = 0;
  ASSERT_EQ(serializePlan(goldenPlan(), buf, len, nullptr), EncodeStatus::kOk);
  JointPlan out;
  EXPECT_EQ(deserializePlan(buf, 10, out), DecodeStatus::kTooShort);
  EXPECT_EQ(deserializePlan(buf, len - 1, out), DecodeStatus::kBadLength);
  buf[0] = 2;
  EXPECT_EQ(deserializePlan(buf, len, out), DecodeStatus::kBadVersion);
  buf[0] = 1;
  buf[1] = 0;
  EXPECT_EQ(deserializePlan(buf, len, out), DecodeStatus::kBadSteps);
  buf[1] = 1;
  EXPECT_EQ(deserializePlan(buf, len, out), DecodeStatus::kOk);
}

TEST(PlanTrajectory, SamplingIsTheExactDoubleIntegrator) {
  JointPlan p = goldenPlan();
  p.steps = 2;
  p.u[1][0] = -1.0;
  PlanTrajectory t{p, {}, {}};
  t.rebuild();
  const JointReference mid = t.sample(p.start_time_us + 50000);
  EXPECT_NEAR(mid.q[0], 0.5 + 0.5 * 1.0 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(mid.qd[0], 0.05, 1e-12);
  EXPECT_EQ(mid.qdd[0], 1.0);
  const JointReference end = t.sample(p.start_time_us + 200000);
  EXPECT_NEAR(end.qd[0], 0.0, 1e-12);
  EXPECT_NEAR(end.q[0], 0.5 + 0.005 + 0.01 - 0.005, 1e-12);
  EXPECT_EQ(end.qdd[0], 0.0);
}

}  // namespace
}  // namespace hri::protocol
