#include "perception/camera_calibration.hpp"

#include <fstream>
#include <ostream>

#include <gtest/gtest.h>

#include "test_scenes.hpp"

namespace hri::perception {
namespace {

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(CameraCalibration, SaveAndLoadRoundTrip) {
  CameraCalibration c = defaultSyntheticCalibration(640, 480);
  c.colour.distortion = (cv::Mat_<double>(1, 5) << 0.1, -0.05, 0.001, -0.002, 0.01);
  CameraIntrinsics depth = pinholeIntrinsics(320, 240, 290.0, 291.0, 160.0, 120.0);
  c.depth = depth;
  c.depth_to_colour(0, 3) = 0.025;
  c.depth_scale = 0.00025;
  const std::string path = test::freshFolder("calibration") + "/camera.yml";
  ASSERT_TRUE(saveCalibration(path, c).ok());
  CameraCalibration back;
  const Status s = loadCalibration(path, back);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(back.colour.width, 640);
  EXPECT_EQ(back.colour.height, 480);
  EXPECT_DOUBLE_EQ(back.colour.fx(), c.colour.fx());
  EXPECT_DOUBLE_EQ(back.colour.distortion.at<double>(0, 4), 0.01);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NEAR(back.camera_to_base(i / 4, i % 4), c.camera_to_base(i / 4, i % 4), 1e-12);
  }
  ASSERT_TRUE(back.depth.has_value());
  EXPECT_EQ(back.depth->width, 320);
  EXPECT_DOUBLE_EQ(back.depth->fy(), 291.0);
  EXPECT_DOUBLE_EQ(back.depth_to_colour(0, 3), 0.025);
  EXPECT_DOUBLE_EQ(back.depth_scale, 0.00025);
}

TEST(CameraCalibration, ReadsOpenCvCalibrationFileWithoutOptionalKeys) {
  const std::string path = test::freshFolder("calibration_plain") + "/camera.yml";
  writeText(path, R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 600., 0., 320., 0., 600., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.1, -0.2, 0., 0., 0. ]
camera_to_base: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 1., 0., 0., 0.5, 0., 1., 0., 0., 0., 0., 1., 1., 0., 0., 0., 1. ]
)");
  CameraCalibration c;
  const Status s = loadCalibration(path, c);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(c.depth.has_value());
  EXPECT_DOUBLE_EQ(c.depth_scale, 1.0 / 5000.0);
  EXPECT_DOUBLE_EQ(c.camera_to_base(0, 3), 0.5);
  EXPECT_DOUBLE_EQ(c.colour.distortion.at<double>(0, 1), -0.2);
}

struct BadCase {
  const char* what;
  const char* yaml;
  const char* expected;  // substring of the error
};
// The case's name, not its bytes: gtest and ctest name each test after it ("Test/missing_K").
void PrintTo(const BadCase& c, std::ostream* os) {
  for (const char* p = c.what; *p != '\0'; ++p) *os << (*p == ' ' ? '_' : *p);
}

class BadCalibration : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCalibration, IsRejectedWithAMessageNamingTheProblem) {
  const std::string path = test::freshFolder("calibration_bad") + "/camera.yml";
  writeText(path, GetParam().yaml);
  CameraCalibration c;
  const Status s = loadCalibration(path, c);
  ASSERT_FALSE(s.ok()) << GetParam().what;
  EXPECT_NE(s.message().find(GetParam().expected), std::string::npos) << s.message();
}

constexpr const char* kK =
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 600., 0., 320., 0., 600., 240., 0., 0., 1. ]\n";
constexpr const char* kT =
    "camera_to_base: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
    "   data: [ 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n";

const std::string kHeader = "%YAML:1.0\n---\n";
const std::string kSize = "image_width: 640\nimage_height: 480\n";
const std::string kMissingK = kHeader + kSize + kT;
const std::string kMissingT = kHeader + kSize + kK;
const std::string kMissingWidth = kHeader + "image_height: 480\n" + kK + kT;
const std::string kNotRigid =
    kHeader + kSize + kK +
    "camera_to_base: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
    "   data: [ 2., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n";
const std::string kNegativeFocal =
    kHeader + kSize +
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ -600., 0., 320., 0., 600., 240., 0., 0., 1. ]\n" +
    kT;
const std::string kWrongShape = kHeader + kSize +
                                "camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: "
                                "d\n   data: [ 1., 0., 0., 1. ]\n" +
                                kT;
const std::string kBadDistortion =
    kHeader + kSize + kK + kT +
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 3\n   dt: d\n"
    "   data: [ 0.1, 0.1, 0.1 ]\n";
const std::string kGarbage = "this is { not: [ a calibration";
// Found by fuzz_camera_calibration: OpenCV 4.6's reader never returned on this file.
const std::string kHeaderIntoContent =
    "%YAML:1.xxxxxxxxstortion_coefficients: !!opeix\n   dt: d\n ncv-matrix\n   ro";
std::string withK(const std::string& data) {
  return kHeader + kSize + "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n" +
         "   data: [ " + data + " ]\n" + kT;
}
const std::string kTinyFocal = withK("1e-300, 0., 320., 0., 1e-300, 240., 0., 0., 1.");
const std::string kHugeFocal = withK("600., 0., 320., 0., 1e9, 240., 0., 0., 1.");
const std::string kNanFocal = withK(".nan, 0., 320., 0., 600., 240., 0., 0., 1.");
const std::string kSkew = withK("600., 2.5, 320., 0., 600., 240., 0., 0., 1.");
const std::string kFarCamera =
    kHeader + kSize + kK +
    "camera_to_base: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
    "   data: [ 1., 0., 0., 1e6, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]\n";
const std::string kNotAMap = kHeader + "- 1\n- 2\n";

INSTANTIATE_TEST_SUITE_P(
    Files, BadCalibration,
    ::testing::Values(BadCase{"missing K", kMissingK.c_str(), "camera_matrix"},
                      BadCase{"missing T", kMissingT.c_str(), "camera_to_base"},
                      BadCase{"missing width", kMissingWidth.c_str(), "image_width"},
                      BadCase{"not rigid", kNotRigid.c_str(), "rotation"},
                      BadCase{"negative focal", kNegativeFocal.c_str(), "focal"},
                      BadCase{"2x2 K", kWrongShape.c_str(), "3x3"},
                      BadCase{"3 distortion coefficients", kBadDistortion.c_str(), "4, 5, 8"},
                      BadCase{"garbage", kGarbage.c_str(), "camera.yml"},
                      BadCase{"header runs into the content (OpenCV hangs)",
                              kHeaderIntoContent.c_str(), "line 1 must be '%YAML:1.0'"},
                      BadCase{"garbage says what is expected", kGarbage.c_str(), "expected YAML"},
                      BadCase{"not a map", kNotAMap.c_str(), "holding a map with camera_matrix"},
                      BadCase{"tiny focal", kTinyFocal.c_str(), "fx = 1e-300"},
                      BadCase{"huge focal", kHugeFocal.c_str(), "fy = 1e+09"},
                      BadCase{"NaN focal", kNanFocal.c_str(), "non-finite"},
                      BadCase{"skew", kSkew.c_str(), "skew (row 0, column 1) must be 0, got 2.5"},
                      BadCase{"camera 1000 km away", kFarCamera.c_str(),
                              "'camera_to_base' translation is longer than 100 m"}));

TEST(CameraCalibration, MissingFileIsNamed) {
  CameraCalibration c;
  const Status s = loadCalibration("/nonexistent/calib.yml", c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/calib.yml"), std::string::npos);
}

}  // namespace
}  // namespace hri::perception
