#include "perception/synthetic_scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace hri::perception {

namespace {

constexpr int kNone = 0;
constexpr int kTable = 1;
constexpr int kFloor = 2;
constexpr int kWall = 3;
constexpr int kHand = 4;

struct Plane {
  Eigen::Vector3d normal;  // camera frame
  double offset;           // normal . p = offset
};

Plane planeInCamera(const Eigen::Matrix4d& base_to_camera, const Eigen::Vector3d& n_base,
                    double d_base) {
  const Eigen::Matrix3d r = base_to_camera.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = base_to_camera.topRightCorner<3, 1>();
  const Eigen::Vector3d n = r * n_base;
  return {n, d_base + n.dot(t)};
}

// Distance s along ray r (r.z = 1, so s is also the depth z) to the plane, or +inf.
double hitPlane(const Plane& p, const Eigen::Vector3d& r) {
  const double den = p.normal.dot(r);
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double s = p.offset / den;
  return s > 1e-6 ? s : std::numeric_limits<double>::infinity();
}

cv::Vec3b shade(const cv::Vec3d& bgr, double lambert) {
  return cv::Vec3b(cv::saturate_cast<std::uint8_t>(bgr[0] * lambert),
                   cv::saturate_cast<std::uint8_t>(bgr[1] * lambert),
                   cv::saturate_cast<std::uint8_t>(bgr[2] * lambert));
}

}  // namespace

Eigen::Matrix4d lookAtCameraToBase(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 1>(0, 0) = x;
  t.block<3, 1>(0, 1) = y;
  t.block<3, 1>(0, 2) = z;
  t.block<3, 1>(0, 3) = eye;
  return t;
}

CameraCalibration defaultSyntheticCalibration(int width, int height) {
  CameraCalibration c;
  const double f = 600.0 * width / 640.0;
  c.colour = pinholeIntrinsics(width, height, f, f, (width - 1) / 2.0, (height - 1) / 2.0);
  c.camera_to_base =
      lookAtCameraToBase(Eigen::Vector3d(1.7, 0.0, 0.75), Eigen::Vector3d(0.4, 0.0, 0.1));
  c.depth_scale = kTumDepthScale;
  return c;
}

static Status makeRays(const CameraIntrinsics& in, std::vector<Eigen::Vector3d>& out) {
  const int n = in.width * in.height;
  std::vector<cv::Point2f> pixels;
  pixels.reserve(static_cast<std::size_t>(n));
  for (int v = 0; v < in.height; ++v) {
    for (int u = 0; u < in.width; ++u)
      pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
  }
  std::vector<cv::Point2f> normalised;
  if (in.hasDistortion()) {
    cv::undistortPoints(pixels, normalised, cv::Mat(in.camera_matrix), in.distortion);
  } else {
    normalised.resize(pixels.size());
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      normalised[i] = cv::Point2f(static_cast<float>((pixels[i].x - in.cx()) / in.fx()),
                                  static_cast<float>((pixels[i].y - in.cy()) / in.fy()));
    }
  }
  out.resize(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    out[i] = Eigen::Vector3d(normalised[i].x, normalised[i].y, 1.0);
  }
  return Status::success();
}

Status SyntheticSceneRenderer::init(const SyntheticSceneConfig& config) {
  if (Status s = validateCalibration(config.calibration); !s.ok()) return s;
  if (!(config.marker_side_m > 0.005) || !(config.glove_radius_m > 0.005)) {
    return Status::failure("marker_side_m and glove_radius_m must exceed 5 mm");
  }
  if (config.marker_id < 0 || config.marker_id >= 50) {
    return Status::failure("marker_id must be in 0..49 (DICT_4X4_50)");
  }
  config_ = config;
  colour_rays_.width = config.calibration.colour.width;
  colour_rays_.height = config.calibration.colour.height;
  makeRays(config.calibration.colour, colour_rays_.direction);
  if (config.calibration.depth) {
    depth_rays_.width = config.calibration.depth->width;
    depth_rays_.height = config.calibration.depth->height;
    makeRays(*config.calibration.depth, depth_rays_.direction);
  }
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::aruco::drawMarker(dict, config.marker_id, 6, marker_bits_, 1);
  initialised_ = true;
  return Status::success();
}

void SyntheticSceneRenderer::castDepth(const Rays& rays, const Eigen::Matrix4d& camera_to_base,
                                       const HandTrajectorySample& sample, cv::Mat& depth_m,
                                       cv::Mat& dark, cv::Mat* colour, cv::Mat* hand_mask) const {
  const Eigen::Matrix4d base_to_camera = camera_to_base.inverse();
  const Eigen::Matrix3d r_cb = camera_to_base.topLeftCorner<3, 3>();
  const Eigen::Vector3d t_cb = camera_to_base.topRightCorner<3, 1>();
  const Plane table = planeInCamera(base_to_camera, Eigen::Vector3d::UnitZ(), 0.0);
  const Plane floor = planeInCamera(base_to_camera, Eigen::Vector3d::UnitZ(), -0.75);
  const Plane wall = planeInCamera(base_to_camera, Eigen::Vector3d::UnitX(), -0.6);
  const Eigen::Vector3d light_base = Eigen::Vector3d(0.4, 0.2, 1.0).normalized();
  const Eigen::Vector3d light = base_to_camera.topLeftCorner<3, 3>() * light_base;

  const Eigen::Vector3d hand = (base_to_camera * sample.position.homogeneous()).head<3>();
  // Marker plate frame: facing the camera, tilted about its own axes as time goes on.
  const Eigen::Vector3d n0 = -hand.normalized();
  const Eigen::Vector3d u0 = n0.cross(Eigen::Vector3d::UnitY()).normalized();  // image right
  const Eigen::Vector3d v0 = u0.cross(n0);                                     // image down
  const double tilt = config_.marker_max_tilt_rad;
  const Eigen::Matrix3d tilt_r =
      (Eigen::AngleAxisd(tilt * std::sin(0.9 * sample.t), u0) *
       Eigen::AngleAxisd(0.8 * tilt * std::sin(0.6 * sample.t + 1.0), v0))
          .toRotationMatrix();
  const Eigen::Vector3d n = tilt_r * n0;
  const Eigen::Vector3d u = tilt_r * u0;
  const Eigen::Vector3d v = tilt_r * v0;
  const double cell = config_.marker_side_m / 6.0;
  const double plate_half = 4.0 * cell;
  const double radius = config_.glove_radius_m;
  const bool marker = config_.appearance == HandAppearance::kMarker;
  const bool draw_hand = sample.visible;

  depth_m.create(rays.height, rays.width, CV_32FC1);
  dark.create(rays.height, rays.width, CV_8UC1);
  if (colour != nullptr) colour->create(rays.height, rays.width, CV_8UC3);
  if (hand_mask != nullptr) hand_mask->create(rays.height, rays.width, CV_8UC1);
  const double inf = std::numeric_limits<double>::infinity();
  for (int row = 0; row < rays.height; ++row) {
    float* z_out = depth_m.ptr<float>(row);
    std::uint8_t* dark_out = dark.ptr<std::uint8_t>(row);
    cv::Vec3b* c_out = colour != nullptr ? colour->ptr<cv::Vec3b>(row) : nullptr;
    std::uint8_t* m_out = hand_mask != nullptr ? hand_mask->ptr<std::uint8_t>(row) : nullptr;
    for (int col = 0; col < rays.width; ++col) {
      const Eigen::Vector3d& ray = rays.direction[static_cast<std::size_t>(row * rays.width + col)];
      double best = inf;
      int object = kNone;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      bool is_dark = false;
      cv::Vec3d albedo(40, 40, 40);

      double s = hitPlane(table, ray);
      if (s < best) {
        const Eigen::Vector3d p = r_cb * (s * ray) + t_cb;
        if (p.x() >= -0.4 && p.x() <= 1.9 && p.y() >= -0.8 && p.y() <= 0.8) {
          best = s;
          object = kTable;
          normal = table.normal;
          const bool checker = (static_cast<int>(std::floor(p.x() / 0.1)) +
                                static_cast<int>(std::floor(p.y() / 0.1))) %
                                   2 !=
                               0;
          albedo = checker ? cv::Vec3d(70, 110, 160) : cv::Vec3d(60, 95, 140);
        }
      }
      s = hitPlane(wall, ray);
      if (s < best) {
        best = s;
        object = kWall;
        normal = wall.normal;
        albedo = cv::Vec3d(175, 175, 170);
      }
      s = hitPlane(floor, ray);
      if (s < best) {
        best = s;
        object = kFloor;
        normal = floor.normal;
        albedo = cv::Vec3d(70, 70, 75);
      }
      if (draw_hand) {
        if (marker) {
          const double den = n.dot(ray);
          if (den < -1e-9) {
            const double sm = n.dot(hand) / den;
            if (sm > 0.0 && sm < best) {
              const Eigen::Vector3d q = sm * ray - hand;
              const double a = u.dot(q);
              const double b = v.dot(q);
              if (std::abs(a) <= plate_half && std::abs(b) <= plate_half) {
                best = sm;
                object = kHand;
                normal = n;
                const int ci = static_cast<int>(std::floor((a + plate_half) / cell));
                const int ri = static_cast<int>(std::floor((b + plate_half) / cell));
                bool white = true;
                if (ci >= 1 && ci <= 6 && ri >= 1 && ri <= 6) {
                  white = marker_bits_.at<std::uint8_t>(ri - 1, ci - 1) > 127;
                }
                albedo = white ? cv::Vec3d(235, 235, 235) : cv::Vec3d(20, 20, 20);
                is_dark = !white;
              }
            }
          }
        } else {
          const double rc = ray.dot(hand);
          const double rr = ray.squaredNorm();
          const double disc = rc * rc - rr * (hand.squaredNorm() - radius * radius);
          if (disc >= 0.0) {
            const double sg = (rc - std::sqrt(disc)) / rr;
            if (sg > 0.0 && sg < best) {
              best = sg;
              object = kHand;
              normal = (sg * ray - hand) / radius;
              albedo = cv::Vec3d(40, 175, 45);
            }
          }
        }
      }
      if (object == kHand && sample.depth_dropout) {
        z_out[col] = 0.0f;
      } else {
        z_out[col] = object == kNone ? 0.0f : static_cast<float>(best);
      }
      dark_out[col] = is_dark ? 255 : 0;
      if (m_out != nullptr) m_out[col] = object == kHand ? 255 : 0;
      if (c_out != nullptr) {
        const double lambert = 0.45 + 0.55 * std::max(0.0, std::abs(normal.dot(light)));
        c_out[col] = object == kNone ? cv::Vec3b(30, 30, 30) : shade(albedo, lambert);
      }
    }
  }
}

Status SyntheticSceneRenderer::render(const HandTrajectorySample& sample, std::uint64_t frame_index,
                                      RgbdFrame& frame) {
  if (!initialised_) return Status::failure("SyntheticSceneRenderer::render before init");
  if (!sample.position.allFinite() || !std::isfinite(sample.t)) {
    return Status::failure("hand trajectory sample has non-finite values");
  }
  const CameraCalibration& calib = config_.calibration;
  cv::Mat depth_m;
  cv::Mat dark;
  castDepth(colour_rays_, calib.camera_to_base, sample, depth_m, dark, &frame.colour, nullptr);
  if (calib.depth) {
    castDepth(depth_rays_, calib.camera_to_base * calib.depth_to_colour, sample, depth_m, dark,
              nullptr, nullptr);
  }
  const std::uint64_t seed = config_.seed * 1000003ULL + frame_index * 7919ULL + 17ULL;
  applyDepthNoise(config_.noise, depth_m, dark, calib.depth_scale, seed, frame.depth);
  // Optics: slight blur, then sensor noise on the colour image.
  cv::GaussianBlur(frame.colour, frame.colour, cv::Size(3, 3), 0.6);
  if (config_.colour_noise_sigma > 0.0) {
    cv::Mat noise(frame.colour.size(), CV_16SC3);
    cv::RNG rng(seed ^ 0x9e3779b97f4a7c15ULL);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, config_.colour_noise_sigma);
    cv::Mat c16;
    frame.colour.convertTo(c16, CV_16SC3);
    c16 += noise;
    c16.convertTo(frame.colour, CV_8UC3);
  }
  frame.t = sample.t;
  frame.depth_scale = calib.depth_scale;
  return Status::success();
}

}  // namespace hri::perception
