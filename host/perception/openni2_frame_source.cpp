#include "perception/openni2_frame_source.hpp"

#include <OpenNI.h>

#include <cstring>

#include <opencv2/imgproc.hpp>

#if defined(HRI_SANITIZED)
#include <sanitizer/lsan_interface.h>
#endif

namespace hri::perception {

namespace {
// OpenNI2 loads its device drivers with dlopen and they leak on load/unload (LeakSanitizer sees
// only "<unknown module>" frames): not ours to fix, so leak checking pauses around those calls.
struct DriverLeakCheckPause {
#if defined(HRI_SANITIZED)
  DriverLeakCheckPause() {
    __lsan_disable();
  }
  ~DriverLeakCheckPause() {
    __lsan_enable();
  }
#endif
};
}  // namespace

struct OpenNi2FrameSource::Impl {
  bool initialised = false;
  openni::Device device;
  openni::VideoStream colour;
  openni::VideoStream depth;
  bool registered = false;
  bool open = false;

  ~Impl() {
    const DriverLeakCheckPause pause;
    if (open) {
      colour.stop();
      depth.stop();
      colour.destroy();
      depth.destroy();
      device.close();
    }
    if (initialised) openni::OpenNI::shutdown();
  }
};

OpenNi2FrameSource::OpenNi2FrameSource() : impl_(std::make_unique<Impl>()) {}
OpenNi2FrameSource::~OpenNi2FrameSource() = default;

bool OpenNi2FrameSource::depthRegisteredToColour() const {
  return impl_->registered;
}

Status OpenNi2FrameSource::open(const std::string& uri) {
  if (impl_->open) return Status::success();
  const DriverLeakCheckPause pause;
  if (!impl_->initialised) {
    if (openni::OpenNI::initialize() != openni::STATUS_OK) {
      return Status::failure(std::string("OpenNI2 failed to initialise: ") +
                             openni::OpenNI::getExtendedError());
    }
    impl_->initialised = true;
  }
  openni::Array<openni::DeviceInfo> devices;
  openni::OpenNI::enumerateDevices(&devices);
  if (uri.empty() && devices.getSize() == 0) {
    return Status::failure(
        "no OpenNI2 RGB-D camera found: connect a camera (and check its USB permissions), or use "
        "a recorded sequence (--tum DIR)");
  }
  const char* target = uri.empty() ? openni::ANY_DEVICE : uri.c_str();
  if (impl_->device.open(target) != openni::STATUS_OK) {
    return Status::failure("cannot open OpenNI2 device '" +
                           (uri.empty() ? std::string("any") : uri) +
                           "': " + openni::OpenNI::getExtendedError());
  }
  if (impl_->colour.create(impl_->device, openni::SENSOR_COLOR) != openni::STATUS_OK ||
      impl_->depth.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    impl_->device.close();
    return Status::failure(std::string("OpenNI2 device has no colour + depth streams: ") +
                           openni::OpenNI::getExtendedError());
  }
  openni::VideoMode mode = impl_->depth.getVideoMode();
  mode.setPixelFormat(openni::PIXEL_FORMAT_DEPTH_1_MM);
  impl_->depth.setVideoMode(mode);
  mode = impl_->colour.getVideoMode();
  mode.setPixelFormat(openni::PIXEL_FORMAT_RGB888);
  impl_->colour.setVideoMode(mode);
  if (impl_->device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR)) {
    impl_->registered = impl_->device.setImageRegistrationMode(
                            openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) == openni::STATUS_OK;
  }
  impl_->device.setDepthColorSyncEnabled(true);
  if (impl_->depth.start() != openni::STATUS_OK || impl_->colour.start() != openni::STATUS_OK) {
    impl_->colour.destroy();
    impl_->depth.destroy();
    impl_->device.close();
    return Status::failure(std::string("cannot start OpenNI2 streams: ") +
                           openni::OpenNI::getExtendedError());
  }
  impl_->open = true;
  return Status::success();
}

FrameRead OpenNi2FrameSource::next(RgbdFrame& frame) {
  if (!impl_->open) {
    error_ = "OpenNI2 source is not open";
    return FrameRead::kError;
  }
  openni::VideoFrameRef colour;
  openni::VideoFrameRef depth;
  if (impl_->colour.readFrame(&colour) != openni::STATUS_OK ||
      impl_->depth.readFrame(&depth) != openni::STATUS_OK) {
    error_ = std::string("OpenNI2 read failed: ") + openni::OpenNI::getExtendedError();
    return FrameRead::kError;
  }
  if (colour.getVideoMode().getPixelFormat() != openni::PIXEL_FORMAT_RGB888 ||
      depth.getVideoMode().getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM) {
    error_ = "OpenNI2 device does not deliver RGB888 colour and 1 mm depth";
    return FrameRead::kError;
  }
  const cv::Mat rgb(colour.getHeight(), colour.getWidth(), CV_8UC3,
                    const_cast<void*>(colour.getData()),
                    static_cast<std::size_t>(colour.getStrideInBytes()));
  cv::cvtColor(rgb, frame.colour, cv::COLOR_RGB2BGR);
  const cv::Mat d(depth.getHeight(), depth.getWidth(), CV_16UC1, const_cast<void*>(depth.getData()),
                  static_cast<std::size_t>(depth.getStrideInBytes()));
  d.copyTo(frame.depth);
  frame.t = static_cast<double>(colour.getTimestamp()) * 1e-6;
  frame.depth_scale = 0.001;
  return FrameRead::kFrame;
}

}  // namespace hri::perception
