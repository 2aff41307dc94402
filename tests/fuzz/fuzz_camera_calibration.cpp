// libFuzzer: the camera calibration loader (OpenCV FileStorage YAML). Whatever the bytes, a
// Status comes back: no exception escapes and an accepted calibration passes validation.
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "perception/camera_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = hri::fuzz::writeInput(data, size, ".yml");
  hri::perception::CameraCalibration c;
  const hri::perception::Status s = hri::perception::loadCalibration(path, c);
  if (s.ok() && !hri::perception::validateCalibration(c).ok()) std::abort();
  return 0;
}
