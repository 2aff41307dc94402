#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "perception/tum_sequence_reader.hpp"
#include "perception/tum_sequence_writer.hpp"
#include "test_scenes.hpp"

namespace hri::perception {
namespace {

RgbdFrame patternFrame(double t, int seed) {
  RgbdFrame f;
  f.t = t;
  f.colour.create(24, 32, CV_8UC3);
  f.depth.create(24, 32, CV_16UC1);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(f.colour, cv::RNG::UNIFORM, 0, 256);
  rng.fill(f.depth, cv::RNG::UNIFORM, 0, 65536);
  return f;
}

TEST(TumSequence, WrittenFramesReadBackBitExact) {
  const std::string dir = test::freshFolder("tum_roundtrip");
  TumSequenceWriter writer;
  ASSERT_TRUE(writer.open(dir).ok());
  std::vector<RgbdFrame> frames;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(patternFrame(100.0 + i / 30.0, i + 1));
    ASSERT_TRUE(writer.write(frames.back()).ok());
    ASSERT_TRUE(
        writer.writeGroundTruth(frames.back().t, Eigen::Vector3d(i, 0.5, -0.25), i != 1).ok());
  }
  writer.close();

  TumSequenceReader reader;
  const Status s = reader.open(dir);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(reader.pairs().size(), 3u);
  for (int i = 0; i < 3; ++i) {
    RgbdFrame f;
    ASSERT_EQ(reader.next(f), FrameRead::kFrame) << reader.error();
    EXPECT_NEAR(f.t, frames[static_cast<std::size_t>(i)].t, 1e-6);
    EXPECT_EQ(cv::norm(f.colour, frames[static_cast<std::size_t>(i)].colour, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(f.depth, frames[static_cast<std::size_t>(i)].depth, cv::NORM_INF), 0.0);
    EXPECT_DOUBLE_EQ(f.depth_scale, kTumDepthScale);
  }
  RgbdFrame f;
  EXPECT_EQ(reader.next(f), FrameRead::kEnd);

  std::vector<HandGroundTruth> truth;
  ASSERT_TRUE(readHandGroundTruth(dir + "/" + kHandGroundTruthFile, truth).ok());
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_DOUBLE_EQ(truth[2].position.x(), 2.0);
  EXPECT_FALSE(truth[1].visible);
  EXPECT_TRUE(truth[0].visible);
}

TEST(TumSequence, AssociatesNearestDepthAndSkipsUnmatchedColour) {
  const std::string dir = test::freshFolder("tum_assoc");
  std::filesystem::create_directories(dir + "/rgb");
  std::filesystem::create_directories(dir + "/depth");
  const RgbdFrame f = patternFrame(0, 3);
  cv::imwrite(dir + "/rgb/a.png", f.colour);
  cv::imwrite(dir + "/depth/a.png", f.depth);
  std::ofstream(dir + "/rgb.txt")
      << "# comment\n1.000 rgb/a.png\n1.033 rgb/a.png\n2.000 rgb/a.png\n";
  std::ofstream(dir + "/depth.txt") << "1.010 depth/a.png\n1.030 depth/a.png\n1.500 depth/a.png\n";
  TumSequenceReader reader;
  ASSERT_TRUE(reader.open(dir).ok());
  ASSERT_EQ(reader.pairs().size(), 2u);
  EXPECT_DOUBLE_EQ(reader.pairs()[0].depth.t, 1.010);
  EXPECT_DOUBLE_EQ(reader.pairs()[1].depth.t, 1.030);
  EXPECT_EQ(reader.skippedColourImages(), 1u);
}

// A ground-truth line longer than 160 bytes (a fixed buffer once truncated it and ran it into the
// next line) reads back exactly; broken lines are errors naming the file and line.
TEST(TumSequence, LongGroundTruthLinesStayIntact) {
  const std::string dir = test::freshFolder("tum_long_truth");
  TumSequenceWriter writer;
  ASSERT_TRUE(writer.open(dir).ok());
  const Eigen::Vector3d far(1e150, -2e100, 0.5);
  ASSERT_TRUE(writer.writeGroundTruth(1.0, far, true).ok());
  ASSERT_TRUE(writer.writeGroundTruth(2.0, Eigen::Vector3d(0.1, 0.2, 0.3), false).ok());
  EXPECT_FALSE(writer.writeGroundTruth(3.0, Eigen::Vector3d(NAN, 0.0, 0.0), true).ok());
  writer.close();
  const std::string file = dir + "/" + kHandGroundTruthFile;
  std::vector<HandGroundTruth> truth;
  const Status s = readHandGroundTruth(file, truth);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_DOUBLE_EQ(truth[0].position.x(), 1e150);
  EXPECT_DOUBLE_EQ(truth[0].position.y(), -2e100);
  EXPECT_TRUE(truth[0].visible);
  EXPECT_DOUBLE_EQ(truth[1].position.z(), 0.3);
  EXPECT_FALSE(truth[1].visible);
  for (const char* bad : {"1.0,0.1,0.2,0.3,1garbage\n", "1.0,0.1,0.2,0.3,7\n"}) {
    std::ofstream(file) << "t,x,y,z,visible\n" << bad;
    const Status b = readHandGroundTruth(file, truth);
    EXPECT_FALSE(b.ok()) << bad;
    EXPECT_NE(b.message().find(file + ":2"), std::string::npos) << b.message();
  }
}

TEST(TumSequence, BrokenInputsGiveClearErrors) {
  TumSequenceReader reader;
  Status s = reader.open("/nonexistent/sequence");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("does not exist"), std::string::npos);

  const std::string dir = test::freshFolder("tum_broken");
  std::filesystem::create_directories(dir + "/rgb");
  std::filesystem::create_directories(dir + "/depth");
  std::ofstream(dir + "/rgb.txt") << "1.0 rgb/a.png\nnot-a-number rgb/b.png\n";
  std::ofstream(dir + "/depth.txt") << "1.0 depth/a.png\n";
  s = reader.open(dir);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("rgb.txt:2"), std::string::npos) << s.message();

  // Listed images that are missing, or an 8-bit depth image.
  std::ofstream(dir + "/rgb.txt") << "1.0 rgb/a.png\n2.0 rgb/a.png\n";
  std::ofstream(dir + "/depth.txt") << "1.0 depth/missing.png\n2.0 depth/eight_bit.png\n";
  const RgbdFrame f = patternFrame(0, 4);
  cv::imwrite(dir + "/rgb/a.png", f.colour);
  cv::imwrite(dir + "/depth/eight_bit.png", f.colour);
  ASSERT_TRUE(reader.open(dir).ok());
  RgbdFrame frame;
  ASSERT_EQ(reader.next(frame), FrameRead::kError);
  EXPECT_NE(reader.error().find("missing.png"), std::string::npos) << reader.error();
  ASSERT_EQ(reader.next(frame), FrameRead::kError);
  EXPECT_NE(reader.error().find("16-bit"), std::string::npos) << reader.error();

  std::ofstream(dir + "/rgb.txt") << "2.0 rgb/a.png\n1.0 rgb/a.png\n";
  s = reader.open(dir);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("increase"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace hri::perception
