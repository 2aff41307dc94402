#pragma once
// PlantVideo: pictures of a MuJoCo run, rendered offscreen on a machine without a display. The
// OpenGL context is EGL on Mesa's surfaceless platform (llvmpipe in software when there is no
// GPU): no X server, no Xvfb. MuJoCo's own renderer (mjr_*) draws the scene into its offscreen
// buffer; frames go to a folder of PNGs (frame_00000.png, ...) or, for a path ending in .avi, one
// Motion-JPEG file (OpenCV's built-in writer, no codec library needed).
//   open(path, size, fps) once; capture(model, data, t) after every physics step (it renders only
//   when the next frame is due); close() writes the rest.

#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace hri::plant {

struct VideoConfig {
  int width = 640, height = 480;
  double fps = 30.0;
  // The camera: looks at (x, y, z) in the robot's base frame from `distance`, azimuth and
  // elevation in degrees (MuJoCo's free camera).
  double lookat[3] = {0.45, 0.0, 0.35};
  double distance = 2.3, azimuth = 150.0, elevation = -25.0;
};

class PlantVideo {
 public:
  PlantVideo();
  ~PlantVideo();
  PlantVideo(const PlantVideo&) = delete;
  PlantVideo& operator=(const PlantVideo&) = delete;

  // Creates the GL context and the output; false + error (no EGL display, bad path, ...).
  bool open(const std::string& path, const VideoConfig& config, std::string& error);
  // Needs the model once to size MuJoCo's scene and GL buffers (first capture does it).
  bool capture(const mjModel_* model, mjData_* data, double t, std::string& error);
  void close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> g_;
  VideoConfig cfg_{};
  std::string path_;
  bool avi_ = false;
  double next_t_ = 0.0;
  int frames_ = 0;
};

}  // namespace hri::plant
