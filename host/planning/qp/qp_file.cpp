#include "planning/qp/qp_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

namespace hri::qp {

namespace {

using nlohmann::json;

// Reads key `key` as `count` numbers; nulls are allowed (and mean ±infinity) only for bounds.
bool readArray(const json& j, const char* key, std::size_t count, int infinite_sign, double* out,
               std::string& err) {
  auto it = j.find(key);
  if (it == j.end()) {
    err = std::string("missing key '") + key + "'";
    return false;
  }
  if (!it->is_array()) {
    err = std::string("key '") + key + "': expected an array of numbers";
    return false;
  }
  if (it->size() != count) {
    err = std::string("key '") + key + "': expected " + std::to_string(count) + " numbers, got " +
          std::to_string(it->size());
    return false;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const json& v = (*it)[i];
    if (v.is_null() && infinite_sign != 0) {
      out[i] = infinite_sign * kInfinity;
    } else if (v.is_number()) {
      double d = v.get<double>();
      if (!std::isfinite(d) && infinite_sign == 0) {
        err = std::string("key '") + key + "': entry " + std::to_string(i) + " is not finite";
        return false;
      }
      if (infinite_sign != 0 && std::abs(d) >= kInfinity) d = d > 0 ? kInfinity : -kInfinity;
      out[i] = d;
    } else {
      err = std::string("key '") + key + "': entry " + std::to_string(i) + " is " +
            (v.is_null() ? "null (only bounds may be null)" : "not a number");
      return false;
    }
  }
  return true;
}

bool readSize(const json& j, const char* key, int max, int& out, std::string& err) {
  auto it = j.find(key);
  if (it == j.end()) {
    err = std::string("missing key '") + key + "'";
    return false;
  }
  if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() > max) {
    err = std::string("key '") + key + "': expected an integer in 0.." + std::to_string(max);
    return false;
  }
  out = static_cast<int>(it->get<long long>());
  return true;
}

}  // namespace

QpFileResult parseQpJson(const std::string& text, const std::string& source) {
  QpFileResult r;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e400
    r.error = source + ": not valid JSON: " + e.what();
    return r;
  }
  if (!j.is_object()) {
    r.error = source + ": expected a JSON object";
    return r;
  }
  std::string err;
  int n = 0;
  int m = 0;
  if (!readSize(j, "n", kMaxQpFileVariables, n, err) ||
      !readSize(j, "m", kMaxQpFileConstraints, m, err)) {
    r.error = source + ": " + err;
    return r;
  }
  if (n == 0) {
    r.error = source + ": key 'n': a problem needs at least one variable";
    return r;
  }
  // Array lengths before allocating: a short file claiming a large n is refused here.
  const std::size_t nn = static_cast<std::size_t>(n), mm = static_cast<std::size_t>(m);
  for (const auto& [key, count] : {std::pair<const char*, std::size_t>{"H", nn * nn},
                                   {"g", nn},
                                   {"A", mm * nn},
                                   {"lbA", mm},
                                   {"ubA", mm},
                                   {"lb", nn},
                                   {"ub", nn}}) {
    const auto it = j.find(key);
    if (it != j.end() && it->is_array() && it->size() != count) {
      r.error = source + ": key '" + key + "': expected " + std::to_string(count) +
                " numbers, got " + std::to_string(it->size());
      return r;
    }
  }
  QpProblem p = QpProblem::unconstrained(n, m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Hrow(n, n);
  const bool ok = readArray(j, "H", std::size_t(n) * n, 0, Hrow.data(), err) &&
                  readArray(j, "g", n, 0, p.g.data(), err) &&
                  readArray(j, "A", std::size_t(m) * n, 0, p.A.data(), err) &&
                  readArray(j, "lbA", m, -1, p.lbA.data(), err) &&
                  readArray(j, "ubA", m, +1, p.ubA.data(), err) &&
                  readArray(j, "lb", n, -1, p.lb.data(), err) &&
                  readArray(j, "ub", n, +1, p.ub.data(), err);
  if (!ok) {
    r.error = source + ": " + err;
    return r;
  }
  p.H = Hrow;
  if ((p.H - p.H.transpose()).cwiseAbs().maxCoeff() >
      1e-9 * std::max(1.0, p.H.cwiseAbs().maxCoeff())) {
    r.error = source + ": key 'H': matrix is not symmetric";
    return r;
  }
  r.problem = std::move(p);
  return r;
}

QpFileResult readQpFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    QpFileResult r;
    r.error = path + ": cannot open file";
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parseQpJson(ss.str(), path);
}

std::string writeQpFile(const std::string& path, const QpProblem& p) {
  auto arr = [](const double* v, std::size_t count, bool bound) {
    json a = json::array();
    for (std::size_t i = 0; i < count; ++i) {
      if (bound && std::abs(v[i]) >= kInfinity) {
        a.push_back(nullptr);
      } else {
        a.push_back(v[i]);
      }
    }
    return a;
  };
  const int n = p.n();
  const int m = p.m();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Hrow = p.H;
  json j;
  j["n"] = n;
  j["m"] = m;
  j["H"] = arr(Hrow.data(), std::size_t(n) * n, false);
  j["g"] = arr(p.g.data(), n, false);
  j["A"] = arr(p.A.data(), std::size_t(m) * n, false);
  j["lbA"] = arr(p.lbA.data(), m, true);
  j["ubA"] = arr(p.ubA.data(), m, true);
  j["lb"] = arr(p.lb.data(), n, true);
  j["ub"] = arr(p.ub.data(), n, true);
  std::ofstream out(path);
  if (!out) return path + ": cannot open for writing";
  out << j.dump() << '\n';
  out.flush();
  if (!out) return path + ": write failed";
  return "";
}

std::vector<std::string> listQpFiles(const std::string& path, std::string& error) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    error = path + ": no such file or folder";
    return files;
  }
  if (!fs::is_directory(path, ec)) {
    files.push_back(path);
    return files;
  }
  for (const auto& e : fs::directory_iterator(path, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("qp-", 0) == 0 && e.path().extension() == ".json") {
      files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) error = path + ": folder holds no qp-*.json file";
  return files;
}

std::string qpFileName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "qp-%06d.json", index);
  return buf;
}

}  // namespace hri::qp
