#include "sim/sim_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hri::sim {

nlohmann::json reportJson(const SimReport& r) {
  nlohmann::json j;
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  j["behaviour"] = r.behaviour;
  j["vmax"] = r.vmax;
  j["dmax"] = r.dmax;
  j["d_safe_m"] = r.d_safe;
  j["scenario"] = r.scenario;
  j["predictor"] = r.predictor;
  j["seed"] = r.seed;
  j["duration_s"] = r.duration_s;
  j["min_distance_m"] = finite(r.min_distance_m);
  j["collisions_while_moving"] = r.collisions_while_moving;
  j["contacts_at_rest"] = r.contacts_at_rest;
  j["joint_limit_violations"] = r.joint_limit_violations;
  j["plans"] = r.plans;
  j["plans_not_at_rest"] = r.plans_not_at_rest;
  j["tasks_completed"] = r.tasks_completed;
  j["task_time_s"] = r.task_time_s;
  j["nominal_ee_speed_mps"] = r.nominal_ee_speed_mps;
  if (r.free_run_ee_speed_mps > 0) j["free_run_ee_speed_mps"] = r.free_run_ee_speed_mps;
  j["peak_ee_speed_during_avoidance_mps"] = r.peak_ee_speed_during_avoidance_mps;
  j["first_deviation_distance_m"] =
      r.first_deviation_distance_m ? finite(*r.first_deviation_distance_m) : nlohmann::json();
  j["infeasible_steps"] = r.infeasible_steps;
  j["avoidance_cycles"] = r.avoidance_cycles;
  j["camera_frames_with_hand"] = r.frames;
  j["camera_frames_detected"] = r.frames_detected;
  j["mpc"] = {{"median_ms", r.mpc_median_ms},
              {"p99_ms", r.mpc_p99_ms},
              {"max_ms", r.mpc_max_ms},
              {"iterations_mean", r.mpc_iterations_mean},
              {"qp_iterations_mean", r.qp_iterations_mean}};
  return j;
}

std::string writeReport(const std::string& path, const SimReport& r) {
  std::ofstream out(path);
  if (!out) return path + ": cannot open for writing";
  out << reportJson(r).dump(2) << '\n';
  out.flush();
  return out ? "" : path + ": write failed";
}

std::string writeLogCsv(const std::string& path, const SimReport& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return path + ": cannot open for writing";
  std::fprintf(f, "t");
  for (int j = 1; j <= 7; ++j) std::fprintf(f, ",q%d", j);
  for (int j = 1; j <= 7; ++j) std::fprintf(f, ",qd%d", j);
  std::fprintf(f,
               ",ee_x,ee_y,ee_z,ee_speed,hand_present,hand_x,hand_y,hand_z,clearance,d_safe,"
               "avoiding\n");
  for (const LogRow& row : r.log) {
    std::fprintf(f, "%.3f", row.t);
    for (int j = 0; j < 7; ++j) std::fprintf(f, ",%.6f", row.q[j]);
    for (int j = 0; j < 7; ++j) std::fprintf(f, ",%.6f", row.qd[j]);
    std::fprintf(f, ",%.5f,%.5f,%.5f,%.5f,%d,%.5f,%.5f,%.5f,", row.ee.x(), row.ee.y(), row.ee.z(),
                 row.ee_speed, row.hand_present ? 1 : 0, row.hand.x(), row.hand.y(), row.hand.z());
    if (std::isfinite(row.clearance)) std::fprintf(f, "%.5f", row.clearance);
    std::fprintf(f, ",%.4f,%d\n", row.d_safe, row.avoiding ? 1 : 0);
  }
  const bool ok = std::fflush(f) == 0;
  std::fclose(f);
  return ok ? "" : path + ": write failed";
}

namespace {
struct Panel {
  cv::Rect area;
  double x0, x1, y0, y1;
  cv::Point map(double x, double y) const {
    const double u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);
    return {area.x + static_cast<int>(u * area.width),
            area.y + area.height - static_cast<int>(std::clamp(v, 0.0, 1.0) * area.height)};
  }
};

void axes(cv::Mat& img, const Panel& p, const std::string& title, const std::string& xlabel,
          const std::string& ylabel) {
  cv::rectangle(img, p.area, cv::Scalar(0, 0, 0), 1);
  cv::putText(img, title, {p.area.x, p.area.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1);
  cv::putText(img, xlabel, {p.area.x + p.area.width - 120, p.area.y + p.area.height + 32},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1);
  cv::putText(img, ylabel, {p.area.x - 60, p.area.y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0},
              1);
  for (int i = 0; i <= 4; ++i) {
    char buf[32];
    const double x = p.x0 + (p.x1 - p.x0) * i / 4, y = p.y0 + (p.y1 - p.y0) * i / 4;
    std::snprintf(buf, sizeof(buf), "%.2f", x);
    cv::putText(img, buf, p.map(x, p.y0) + cv::Point(-12, 16), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                {60, 60, 60}, 1);
    std::snprintf(buf, sizeof(buf), "%.2f", y);
    cv::putText(img, buf, p.map(p.x0, y) + cv::Point(-42, 4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                {60, 60, 60}, 1);
  }
}

std::string save(const std::string& path, const cv::Mat& img) {
  try {
    if (!cv::imwrite(path, img)) return path + ": cannot write PNG";
  } catch (const cv::Exception& e) {
    return path + ": " + e.what();
  }
  return "";
}
}  // namespace

std::string writeTimePlot(const std::string& path, const SimReport& r) {
  if (r.log.empty()) return path + ": no time series to plot";
  cv::Mat img(620, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  const double t1 = r.log.back().t;
  double vmax = 0.1;
  for (const LogRow& row : r.log) vmax = std::max(vmax, row.ee_speed * 1.1);
  Panel speed{{80, 40, 880, 230}, 0, t1, 0, vmax};
  Panel clear{{80, 340, 880, 230}, 0, t1, 0, 0.8};
  for (const Panel* p : {&speed, &clear}) {
    for (std::size_t i = 0; i + 1 < r.log.size(); ++i) {  // avoidance phases shaded
      if (!r.log[i].avoiding) continue;
      const cv::Point a = p->map(r.log[i].t, p->y1), b = p->map(r.log[i + 1].t, p->y0);
      cv::rectangle(img, cv::Rect(a, b), cv::Scalar(215, 235, 255), cv::FILLED);
    }
  }
  axes(img, speed, "end-effector speed (m/s); shaded: avoidance active", "time (s)", "m/s");
  axes(img, clear, "clearance robot-hand (m, libccd); dashed: d_safe", "time (s)", "m");
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    cv::line(img, speed.map(r.log[i - 1].t, r.log[i - 1].ee_speed),
             speed.map(r.log[i].t, r.log[i].ee_speed), {200, 80, 0}, 2);
    if (std::isfinite(r.log[i - 1].clearance) && std::isfinite(r.log[i].clearance)) {
      cv::line(img, clear.map(r.log[i - 1].t, r.log[i - 1].clearance),
               clear.map(r.log[i].t, r.log[i].clearance), {0, 120, 0}, 2);
    }
  }
  for (double t = 0; t < t1; t += t1 / 60) {
    cv::line(img, clear.map(t, r.d_safe), clear.map(t + t1 / 120, r.d_safe), {0, 0, 200}, 1);
  }
  cv::putText(img,
              r.behaviour + "  v_max=" + std::to_string(r.vmax).substr(0, 4) +
                  "  d_max=" + std::to_string(r.dmax).substr(0, 4) + "  " + r.scenario,
              {80, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1);
  return save(path, img);
}

std::string writeSpeedDistancePlot(const std::string& path, const SimReport& r) {
  if (r.log.empty()) return path + ": no time series to plot";
  cv::Mat img(420, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  double vmax = 0.1;
  for (const LogRow& row : r.log) vmax = std::max(vmax, row.ee_speed * 1.1);
  Panel p{{80, 40, 520, 310}, 0.0, 0.6, 0.0, vmax};
  axes(img, p, r.behaviour + ": EE speed vs hand distance (approach)", "distance (m)", "m/s");
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    const LogRow& a = r.log[i - 1];
    const LogRow& b = r.log[i];
    if (!std::isfinite(a.clearance) || !std::isfinite(b.clearance)) continue;
    if (b.clearance > 0.6 || b.clearance >= a.clearance) continue;  // approaching only
    cv::circle(img, p.map(b.clearance, b.ee_speed), 2,
               b.avoiding ? cv::Scalar(0, 90, 230) : cv::Scalar(160, 160, 160), cv::FILLED);
  }
  cv::putText(img, "orange: avoidance active", {90, 395}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              {0, 90, 230}, 1);
  return save(path, img);
}

}  // namespace hri::sim
