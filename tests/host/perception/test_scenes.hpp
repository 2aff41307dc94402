#pragma once
// Shared helpers for the perception tests: small rendered scenes and temp folders.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "perception/synthetic_scene_renderer.hpp"

namespace hri::perception::test {

inline SyntheticSceneConfig sceneConfig(HandAppearance appearance, int width, int height,
                                        bool noisy = true) {
  SyntheticSceneConfig c;
  c.calibration = defaultSyntheticCalibration(width, height);
  c.appearance = appearance;
  if (!noisy) {
    c.noise = noiselessDepth();
    c.colour_noise_sigma = 0.0;
  }
  return c;
}

// A fresh, empty folder under the build tree, one per test (ctest runs tests in parallel).
inline std::string freshFolder(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name()
                                     : std::string("no_test");
  for (char& c : test) {
    if (c == '/') c = '_';
  }
  const std::filesystem::path p =
      std::filesystem::path(HRI_BINARY_DIR) / "test_output" / "perception" / test / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace hri::perception::test
