#include "perception/openni2_frame_source.hpp"

#include <gtest/gtest.h>

namespace hri::perception {
namespace {

// CI machines have no RGB-D camera: opening must fail with a message that says so, and reading
// from the unopened source is an error, not a crash.
TEST(OpenNi2FrameSource, WithoutADeviceSaysSo) {
  OpenNi2FrameSource source;
  const Status s = source.open();
  if (s.ok()) GTEST_SKIP() << "an OpenNI2 device is connected";
  EXPECT_NE(s.message().find("OpenNI2"), std::string::npos) << s.message();
  RgbdFrame frame;
  EXPECT_EQ(source.next(frame), FrameRead::kError);
  EXPECT_FALSE(source.error().empty());
  OpenNi2FrameSource named;
  const Status n = named.open("no-such-device-uri");
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.message().find("no-such-device-uri"), std::string::npos) << n.message();
}

}  // namespace
}  // namespace hri::perception
