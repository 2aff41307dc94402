#include "perception/camera_calibration.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/LU>
#include <opencv2/core/eigen.hpp>

namespace hri::perception {

namespace {

// The project's range check (hri::inRange): NaN fails both comparisons, so it is never in range.
bool inRange(double x, double lo, double hi) {
  return x >= lo && x <= hi;
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The first line OpenCV's reader needs: "%YAML:1.x" or "%YAML 1.x" (YAML), "<?xml" (XML) or "{"
// (JSON). Checked before OpenCV sees the file: OpenCV 4.6's YAML reader never returns on some
// files whose header runs into the content (found by fuzz_camera_calibration: "%YAML:1.xxx…").
bool plausibleFileStorageHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  const bool yaml = line.size() == 9 && line.compare(0, 5, "%YAML") == 0 &&
                    (line[5] == ':' || line[5] == ' ') && line.compare(6, 2, "1.") == 0 &&
                    std::isdigit(static_cast<unsigned char>(line[8]));
  return yaml || line.rfind("<?xml", 0) == 0 || line.rfind("{", 0) == 0;
}

// OpenCV's parse errors say "buf" or "isMap()"; say what the file must look like, then OpenCV's
// own words (which carry the line for syntax errors).
std::string fileStorageError(const std::string& path, const cv::Exception& e) {
  std::string opencv = e.msg.empty() ? e.err : e.msg;
  while (!opencv.empty() && std::isspace(static_cast<unsigned char>(opencv.back()))) {
    opencv.pop_back();
  }
  return "calibration file '" + path +
         "' is not a valid OpenCV FileStorage file (expected YAML starting with '%YAML:1.0' or "
         "XML, holding a map with camera_matrix, image_width, image_height, camera_to_base; "
         "docs/perception.md); OpenCV: " +
         opencv;
}

bool allFinite(const cv::Mat& m) {
  return cv::checkRange(m, true, nullptr, -1e12, 1e12);
}

Status validateIntrinsics(const CameraIntrinsics& in, const std::string& prefix) {
  if (in.width <= 0 || in.height <= 0 || in.width > 16384 || in.height > 16384) {
    return Status::failure(prefix + "image_width/image_height must be in 1..16384, got " +
                           std::to_string(in.width) + "x" + std::to_string(in.height));
  }
  const cv::Mat k(in.camera_matrix);
  if (!allFinite(k)) {
    return Status::failure(prefix + "camera_matrix has non-finite entries or entries beyond ±1e12");
  }
  // A tiny focal length turns a pixel into kilometres (1e-300 gave positions of 1e300 m).
  if (!inRange(in.fx(), kMinFocalLengthPx, kMaxFocalLengthPx) ||
      !inRange(in.fy(), kMinFocalLengthPx, kMaxFocalLengthPx)) {
    return Status::failure(prefix + "camera_matrix focal lengths fx, fy must be in [" +
                           shortNumber(kMinFocalLengthPx) + ", " + shortNumber(kMaxFocalLengthPx) +
                           "] pixels, got fx = " + shortNumber(in.fx()) +
                           ", fy = " + shortNumber(in.fy()));
  }
  // Deprojection assumes square-cornered pixels; a skew would be silently ignored.
  if (in.camera_matrix(0, 1) != 0.0) {
    return Status::failure(prefix + "camera_matrix skew (row 0, column 1) must be 0, got " +
                           shortNumber(in.camera_matrix(0, 1)) +
                           " (skewed pixels are not supported)");
  }
  if (in.camera_matrix(1, 0) != 0.0 || in.camera_matrix(2, 0) != 0.0 ||
      in.camera_matrix(2, 1) != 0.0 || in.camera_matrix(2, 2) != 1.0) {
    return Status::failure(prefix + "camera_matrix must be [fx s cx; 0 fy cy; 0 0 1]");
  }
  if (in.cx() < 0.0 || in.cx() > in.width || in.cy() < 0.0 || in.cy() > in.height) {
    return Status::failure(prefix + "camera_matrix principal point lies outside the image");
  }
  const int n = static_cast<int>(in.distortion.total());
  if (!in.distortion.empty()) {
    if (in.distortion.type() != CV_64F || (in.distortion.rows != 1 && in.distortion.cols != 1)) {
      return Status::failure(prefix + "distortion_coefficients must be a 1xN double matrix");
    }
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
      return Status::failure(prefix + "distortion_coefficients must have 4, 5, 8, 12 or 14 " +
                             "entries, got " + std::to_string(n));
    }
    if (!allFinite(in.distortion)) {
      return Status::failure(prefix + "distortion_coefficients has non-finite entries");
    }
  }
  return Status::success();
}

// Reads a small matrix; its declared size is checked before OpenCV allocates rows x cols
// (fuzz_camera_calibration: "rows: 1000000000" made cv::Mat::create allocate 48 GB).
Status readSmallMat(const cv::FileStorage& fs, const std::string& key, cv::Mat& out) {
  const cv::FileNode node = fs[key];
  if (node.isMap()) {
    const cv::FileNode rows = node["rows"], cols = node["cols"];
    if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 0 ||
        static_cast<int>(cols) < 0 ||
        static_cast<long long>(static_cast<int>(rows)) * static_cast<int>(cols) > 64) {
      return Status::failure("'" + key + "' must be a small matrix (at most 64 entries)");
    }
  }
  node >> out;
  return Status::success();
}

Status readIntrinsics(const cv::FileStorage& fs, const std::string& prefix, CameraIntrinsics& out) {
  cv::Mat k;
  if (Status s = readSmallMat(fs, prefix + "camera_matrix", k); !s.ok()) return s;
  if (k.empty()) return Status::failure("missing key '" + prefix + "camera_matrix'");
  if (k.rows != 3 || k.cols != 3) {
    return Status::failure("'" + prefix + "camera_matrix' must be 3x3, got " +
                           std::to_string(k.rows) + "x" + std::to_string(k.cols));
  }
  k.convertTo(k, CV_64F);
  out.camera_matrix = cv::Matx33d(k);
  cv::Mat d;
  if (Status s = readSmallMat(fs, prefix + "distortion_coefficients", d); !s.ok()) return s;
  if (d.empty()) {
    out.distortion = cv::Mat::zeros(1, 5, CV_64F);
  } else {
    d.convertTo(d, CV_64F);
    out.distortion = d.reshape(1, 1).clone();
  }
  const cv::FileNode w = fs[prefix + "image_width"];
  const cv::FileNode h = fs[prefix + "image_height"];
  if (w.empty() || !w.isInt()) {
    return Status::failure("missing or non-integer key '" + prefix + "image_width'");
  }
  if (h.empty() || !h.isInt()) {
    return Status::failure("missing or non-integer key '" + prefix + "image_height'");
  }
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  return Status::success();
}

Status readTransform(const cv::FileStorage& fs, const std::string& key, bool required,
                     Eigen::Matrix4d& out) {
  cv::Mat t;
  if (Status s = readSmallMat(fs, key, t); !s.ok()) return s;
  if (t.empty()) {
    if (required) return Status::failure("missing key '" + key + "' (4x4 transform)");
    return Status::success();
  }
  if (t.rows != 4 || t.cols != 4) {
    return Status::failure("'" + key + "' must be 4x4, got " + std::to_string(t.rows) + "x" +
                           std::to_string(t.cols));
  }
  t.convertTo(t, CV_64F);
  cv::cv2eigen(t, out);
  return validateRigidTransform(out, key);
}

void writeIntrinsics(cv::FileStorage& fs, const std::string& prefix, const CameraIntrinsics& in) {
  fs << prefix + "camera_matrix" << cv::Mat(in.camera_matrix);
  fs << prefix + "distortion_coefficients" << in.distortion;
  fs << prefix + "image_width" << in.width;
  fs << prefix + "image_height" << in.height;
}

}  // namespace

CameraIntrinsics pinholeIntrinsics(int width, int height, double fx, double fy, double cx,
                                   double cy) {
  CameraIntrinsics in;
  in.camera_matrix = cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
  in.distortion = cv::Mat::zeros(1, 5, CV_64F);
  in.width = width;
  in.height = height;
  return in;
}

Status validateRigidTransform(const Eigen::Matrix4d& transform, const std::string& name) {
  if (!transform.allFinite()) return Status::failure("'" + name + "' has non-finite entries");
  if (transform.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    return Status::failure("'" + name + "' last row must be [0 0 0 1]");
  }
  const Eigen::Matrix3d r = transform.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-4 ||
      std::abs(r.determinant() - 1.0) > 1e-4) {
    return Status::failure("'" + name + "' rotation part is not a proper rotation (R^T R != I " +
                           "or det(R) != 1)");
  }
  if (!(transform.topRightCorner<3, 1>().norm() <= kMaxTranslationM)) {
    return Status::failure("'" + name + "' translation is longer than " +
                           shortNumber(kMaxTranslationM) + " m");
  }
  return Status::success();
}

Status validateCalibration(const CameraCalibration& c) {
  if (Status s = validateIntrinsics(c.colour, ""); !s.ok()) return s;
  if (c.depth) {
    if (Status s = validateIntrinsics(*c.depth, "depth_"); !s.ok()) return s;
  }
  if (Status s = validateRigidTransform(c.camera_to_base, "camera_to_base"); !s.ok()) return s;
  if (Status s = validateRigidTransform(c.depth_to_colour, "depth_to_colour"); !s.ok()) return s;
  if (!(c.depth_scale > 0.0 && c.depth_scale <= 1.0)) {
    return Status::failure("depth_scale must be in (0, 1] metres per unit");
  }
  return Status::success();
}

Status loadCalibration(const std::string& path, CameraCalibration& calibration) {
  if (!std::filesystem::is_regular_file(path)) {
    return Status::failure("calibration file '" + path + "' does not exist");
  }
  if (!plausibleFileStorageHeader(path)) {
    return Status::failure("calibration file '" + path +
                           "' is not a valid OpenCV FileStorage file (expected YAML starting with "
                           "'%YAML:1.0', XML '<?xml' or JSON '{': line 1 must be '%YAML:1.0' "
                           "or one of the others; docs/perception.md)");
  }
  CameraCalibration c;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return Status::failure("cannot open calibration file '" + path + "'");
    if (Status s = readIntrinsics(fs, "", c.colour); !s.ok()) {
      return Status::failure(path + ": " + s.message());
    }
    if (!fs["depth_camera_matrix"].empty()) {
      CameraIntrinsics d;
      if (Status s = readIntrinsics(fs, "depth_", d); !s.ok()) {
        return Status::failure(path + ": " + s.message());
      }
      c.depth = d;
    }
    if (Status s = readTransform(fs, "camera_to_base", true, c.camera_to_base); !s.ok()) {
      return Status::failure(path + ": " + s.message());
    }
    if (Status s = readTransform(fs, "depth_to_colour", false, c.depth_to_colour); !s.ok()) {
      return Status::failure(path + ": " + s.message());
    }
    const cv::FileNode scale = fs["depth_scale"];
    if (!scale.empty()) {
      if (!scale.isReal() && !scale.isInt()) {
        return Status::failure(path + ": 'depth_scale' must be a number");
      }
      c.depth_scale = static_cast<double>(scale);
    }
  } catch (const cv::Exception& e) {
    return Status::failure(fileStorageError(path, e));
  } catch (const std::exception& e) {  // FileStorage also throws std::length_error (fuzzing)
    return Status::failure("calibration file '" + path +
                           "' is not valid OpenCV FileStorage: " + e.what());
  }
  if (Status s = validateCalibration(c); !s.ok()) return Status::failure(path + ": " + s.message());
  calibration = c;
  return Status::success();
}

Status saveCalibration(const std::string& path, const CameraCalibration& c) {
  if (Status s = validateCalibration(c); !s.ok()) return s;
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Status::failure("cannot write calibration file '" + path + "'");
    writeIntrinsics(fs, "", c.colour);
    cv::Mat t;
    cv::eigen2cv(c.camera_to_base, t);
    fs << "camera_to_base" << t;
    fs << "depth_scale" << c.depth_scale;
    if (c.depth) {
      writeIntrinsics(fs, "depth_", *c.depth);
      cv::eigen2cv(c.depth_to_colour, t);
      fs << "depth_to_colour" << t;
    }
  } catch (const cv::Exception& e) {
    return Status::failure("cannot write calibration file '" + path + "': " + e.err);
  }
  return Status::success();
}

}  // namespace hri::perception
