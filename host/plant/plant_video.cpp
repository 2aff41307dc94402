#include "plant/plant_video.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

namespace hri::plant {

struct PlantVideo::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  bool scene_made = false;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext gl;
  std::vector<unsigned char> rgb;
  cv::Mat frame;
  cv::VideoWriter writer;

  ~Impl() {
    if (scene_made) {
      mjr_freeContext(&gl);
      mjv_freeScene(&scene);
    }
    if (context != EGL_NO_CONTEXT) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    // The display is not terminated: Mesa would unload its driver, and what the driver keeps
    // for the process would show up as leaks without a module name. eglInitialize on the same
    // display again (the next video) reuses it.
    eglReleaseThread();
  }

  bool makeContext(std::string& error) {
    // Mesa's surfaceless platform: a context with no window and no display server.
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display != nullptr) {
      display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) != EGL_TRUE) {
      error = "no EGL display for offscreen rendering (Mesa's libegl-mesa0 and libgl1-mesa-dri)";
      display = EGL_NO_DISPLAY;
      return false;
    }
    const EGLint attributes[] = {EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE || count < 1 ||
        eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
      error = "EGL offers no OpenGL configuration for offscreen rendering";
      return false;
    }
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT ||
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
      error =
          "cannot make an OpenGL context current (EGL error " + std::to_string(eglGetError()) + ")";
      return false;
    }
    return true;
  }
};

PlantVideo::PlantVideo() = default;
PlantVideo::~PlantVideo() {
  close();
}

bool PlantVideo::open(const std::string& path, const VideoConfig& config, std::string& error) {
  if (config.width < 16 || config.width > 4096 || config.height < 16 || config.height > 4096 ||
      !(config.fps >= 1.0 && config.fps <= 240.0)) {
    error = "video size must be 16..4096 pixels and the rate 1..240 frames/s";
    return false;
  }
  cfg_ = config;
  path_ = path;
  avi_ = path.size() > 4 && path.compare(path.size() - 4, 4, ".avi") == 0;
  std::error_code ec;
  if (!avi_ && !std::filesystem::create_directories(path, ec) && ec) {
    error = "cannot create the video folder '" + path + "': " + ec.message();
    return false;
  }
  g_ = std::make_unique<Impl>();
  if (!g_->makeContext(error)) {
    g_.reset();
    return false;
  }
  if (avi_) {
    g_->writer.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), cfg_.fps,
                    cv::Size(cfg_.width, cfg_.height));
    if (!g_->writer.isOpened()) {
      error = "cannot write the video '" + path + "'";
      g_.reset();
      return false;
    }
  }
  g_->rgb.resize(static_cast<std::size_t>(cfg_.width) * cfg_.height * 3);
  g_->frame.create(cfg_.height, cfg_.width, CV_8UC3);
  next_t_ = 0.0;
  frames_ = 0;
  return true;
}

bool PlantVideo::capture(const mjModel_* model, mjData_* data, double t, std::string& error) {
  if (!g_ || t + 1e-9 < next_t_) return true;
  Impl& g = *g_;
  if (!g.scene_made) {
    mjv_defaultScene(&g.scene);
    mjv_defaultCamera(&g.camera);
    mjv_defaultOption(&g.option);
    mjr_defaultContext(&g.gl);
    mjv_makeScene(model, &g.scene, 2000);
    mjr_makeContext(model, &g.gl, mjFONTSCALE_100);
    g.scene_made = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &g.gl);
    if (g.gl.offWidth < cfg_.width || g.gl.offHeight < cfg_.height) {
      error = "the model's offscreen buffer is " + std::to_string(g.gl.offWidth) + "x" +
              std::to_string(g.gl.offHeight) + ", smaller than the video (visual/global offwidth)";
      return false;
    }
    for (int i = 0; i < 3; ++i) g.camera.lookat[i] = cfg_.lookat[i];
    g.camera.distance = cfg_.distance;
    g.camera.azimuth = cfg_.azimuth;
    g.camera.elevation = cfg_.elevation;
  }
  const mjrRect viewport = {0, 0, cfg_.width, cfg_.height};
  mjv_updateScene(model, data, &g.option, nullptr, &g.camera, mjCAT_ALL, &g.scene);
  mjr_render(viewport, &g.scene, &g.gl);
  char label[64];
  std::snprintf(label, sizeof(label), "t = %.2f s", t);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label, nullptr, &g.gl);
  mjr_readPixels(g.rgb.data(), nullptr, viewport, &g.gl);
  // OpenGL's rows run bottom-up and its pixels are RGB; OpenCV's are top-down BGR.
  const int row = cfg_.width * 3;
  for (int y = 0; y < cfg_.height; ++y) {
    const unsigned char* src = g.rgb.data() + static_cast<std::size_t>(cfg_.height - 1 - y) * row;
    unsigned char* dst = g.frame.ptr<unsigned char>(y);
    for (int x = 0; x < cfg_.width; ++x) {
      dst[3 * x] = src[3 * x + 2];
      dst[3 * x + 1] = src[3 * x + 1];
      dst[3 * x + 2] = src[3 * x];
    }
  }
  if (avi_) {
    g.writer.write(g.frame);
  } else {
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%05d.png", frames_);
    if (!cv::imwrite(path_ + name, g.frame)) {
      error = "cannot write '" + path_ + name + "'";
      return false;
    }
  }
  ++frames_;
  next_t_ = frames_ / cfg_.fps;
  return true;
}

void PlantVideo::close() {
  if (g_ && avi_) g_->writer.release();
  g_.reset();
}

}  // namespace hri::plant
