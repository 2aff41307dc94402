#include "prediction/lstm_weights_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hri::prediction::lstm {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

ModelFile someModel() {
  ModelFile m;
  m.weights.enc0.wx.setConstant(0.25);
  m.weights.dec1.wh(3, 7) = -1.5;
  m.weights.out_b << 0.1, -0.2, 1e-12;
  m.scale_m = 0.0021;
  m.uncertainty_p95["lstm"] = {0.25, 0.5, 0.75};  // exact in binary: the file text is known
  m.meta.emplace(std::string("seed"), std::string("7"));
  return m;
}

std::string readAll(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LstmWeightsFile, RoundTripsExactly) {
  const std::string p = tempPath("hri_lstm_rt.txt");
  std::string err;
  ASSERT_TRUE(saveModelFile(p, someModel(), &err)) << err;
  ModelFile back;
  const LoadResult r = loadModelFile(p, &back);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(back.weights.enc0.wx, someModel().weights.enc0.wx);
  EXPECT_EQ(back.weights.dec1.wh(3, 7), -1.5);
  EXPECT_EQ(back.weights.out_b, someModel().weights.out_b);
  EXPECT_EQ(back.scale_m, 0.0021);
  EXPECT_EQ(back.uncertainty_p95.at("lstm").size(), 3u);
  EXPECT_EQ(back.meta.at("seed"), "7");
  EXPECT_EQ(back.weights.baseline_gain, 0.0);  // absent: plain network output
  // The residual-over-constant-velocity gain is stored when set.
  ModelFile residual = someModel();
  residual.weights.baseline_gain = 1.0;
  ASSERT_TRUE(saveModelFile(p, residual, &err)) << err;
  ASSERT_NE(readAll(p).find("tensor out.baseline 1 1"), std::string::npos);
  ASSERT_TRUE(loadModelFile(p, &back).ok);
  EXPECT_EQ(back.weights.baseline_gain, 1.0);
}

TEST(LstmWeightsFile, BaselineGainMustBeOneNumberOnce) {
  const std::string p = tempPath("hri_lstm_gain.txt");
  std::string err;
  ModelFile residual = someModel();
  residual.weights.baseline_gain = 1.0;
  ASSERT_TRUE(saveModelFile(p, residual, &err)) << err;
  const std::string text = readAll(p);
  const std::string rec = "tensor out.baseline 1 1\n1\n";
  const size_t at = text.find(rec);
  ASSERT_NE(at, std::string::npos);
  ModelFile m;
  std::ofstream(p) << text.substr(0, at) << "tensor out.baseline 1 2\n1 1\n"
                   << text.substr(at + rec.size());
  LoadResult r = loadModelFile(p, &m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("'out.baseline' has shape 1x2, expected 1x1"), std::string::npos)
      << r.error;
  std::ofstream(p) << text.substr(0, at) << rec << rec << text.substr(at + rec.size());
  r = loadModelFile(p, &m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("'out.baseline' appears twice"), std::string::npos) << r.error;
}

// Writes the saved model with one textual substitution and returns the load error.
std::string errorAfter(const std::string& from, const std::string& to) {
  // One file per test: ctest runs the tests of this file in parallel.
  const std::string p =
      tempPath(std::string("hri_lstm_bad_") +
               testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
  std::string err;
  EXPECT_TRUE(saveModelFile(p, someModel(), &err));
  std::string text = readAll(p);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::ofstream(p) << text.substr(0, at) << to << text.substr(at + from.size());
  ModelFile m;
  const LoadResult r = loadModelFile(p, &m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(p), std::string::npos) << r.error;  // names the file
  return r.error;
}

TEST(LstmWeightsFile, ErrorsNameTheTensorAndShape) {
  EXPECT_NE(errorAfter("tensor enc1.wx 96 24", "tensor enc1.wx 96 23")
                .find("'enc1.wx' has shape 96x23, expected 96x24"),
            std::string::npos);
  EXPECT_NE(errorAfter("hri-lstm-predictor 1", "hri-lstm-predictor 9").find("version 9"),
            std::string::npos);
  EXPECT_NE(errorAfter("tensor out.b 3 1", "tensor out.q 3 1").find("unknown tensor 'out.q'"),
            std::string::npos);
  EXPECT_NE(errorAfter("\nend\n", "\n").find("missing 'end'"), std::string::npos);
  EXPECT_NE(errorAfter("hidden=24", "hidden=32").find("do not match"), std::string::npos);
  EXPECT_NE(errorAfter("-1.5", "nan").find("'dec1.wh'"), std::string::npos);
}

// The radii inflate the forecast hand: a negative one would shrink the planner's safety margin.
TEST(LstmWeightsFile, UncertaintyRadiiMustBeNonNegativeAndFewEnough) {
  const std::string radii = "tensor uncertainty.lstm 1 3\n0.25 0.5 0.75";
  EXPECT_NE(errorAfter(radii, "tensor uncertainty.lstm 1 3\n0.25 -0.44 0.75")
                .find("'uncertainty.lstm' step 1: radius -0.44"),
            std::string::npos);
  EXPECT_NE(errorAfter(radii, "tensor uncertainty.lstm 1 3\n0.25 0.5 inf").find("fewer than 3"),
            std::string::npos);
  EXPECT_NE(errorAfter(radii, "tensor uncertainty.lstm 1 3\n0.25 0.5 1e6").find("radius 1e+06"),
            std::string::npos);
  // Size checked before allocating: a huge N in a short file is refused at its header.
  EXPECT_NE(errorAfter(radii, "tensor uncertainty.lstm 1 2000000000\n0.25 0.5 0.75")
                .find("expected 1xN with N <= " + std::to_string(kMaxUncertaintySteps)),
            std::string::npos);
}

TEST(LstmWeightsFile, MissingTensorAndFileAreReported) {
  const std::string p = tempPath("hri_lstm_missing.txt");
  std::ofstream(p) << "hri-lstm-predictor 1\nend\n";
  ModelFile m;
  LoadResult r = loadModelFile(p, &m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("'enc0.wx' is missing"), std::string::npos) << r.error;
  r = loadModelFile(tempPath("hri_lstm_does_not_exist.txt"), &m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace hri::prediction::lstm
