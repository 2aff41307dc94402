#include "sim/sim_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "plot/figure_writer.hpp"

namespace hri::sim {

nlohmann::json reportJson(const SimReport& r) {
  nlohmann::json j;
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  j["behaviour"] = r.behaviour;
  j["vmax"] = r.vmax;
  j["dmax"] = r.dmax;
  j["d_safe_m"] = r.d_safe;
  j["scenario"] = r.scenario;
  j["replay_gated_samples"] = r.replay_gated_samples;
  j["predictor"] = r.predictor;
  j["seed"] = r.seed;
  j["duration_s"] = r.duration_s;
  j["min_distance_m"] = finite(r.min_distance_m);
  j["collisions_while_moving"] = r.collisions_while_moving;
  j["contacts_at_rest"] = r.contacts_at_rest;
  j["joint_limit_violations"] = r.joint_limit_violations;
  j["joint_limit_violations_pushed_by_human"] = r.joint_limit_violations_pushed;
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
  j["fixed_part_stops"] = r.fixed_part_stops;
  j["mpc_infeasible"] = {{"verdicts", r.mpc_infeasible},
                         {"with_certificate_that_checks", r.mpc_infeasible_certified}};
  j["avoidance_cycles"] = r.avoidance_cycles;
  j["camera_frames_with_hand"] = r.frames;
  j["camera_frames_detected"] = r.frames_detected;
  j["human"] = r.human;
  if (r.has_arm) {
    nlohmann::json regions;
    for (int p = 0; p < human::kArmParts; ++p) {
      const pipeline::PartFigures& f = r.parts[static_cast<std::size_t>(p)];
      regions[human::toString(static_cast<human::ArmPart>(p))] = {
          {"min_clearance_m", finite(f.min_clearance_m)},
          {"collisions_while_moving", f.collisions_while_moving},
          {"contacts_at_rest", f.contacts_at_rest}};
    }
    j["arm_regions"] = regions;
    j["arm_samples_out_of_reach"] = r.arm_samples_out_of_reach;
    j["shoulder_walks_along"] = r.shoulder_walks;
    j["human_arm_source"] = r.human_arm_source;
    j["arm_segment_gated_frames"] = r.arm_segment_gated_frames;
  }
  j["mpc"] = {{"median_ms", r.mpc_median_ms},
              {"p99_ms", r.mpc_p99_ms},
              {"max_ms", r.mpc_max_ms},
              {"iterations_mean", r.mpc_iterations_mean},
              {"qp_iterations_mean", r.qp_iterations_mean}};
  // The physics plant's measurements; null for the ideal arm (no contact physics: its contacts
  // are the geometric collisions_while_moving / contacts_at_rest above).
  j["wall_time_s"] = {{"loop", r.wall_time_s}, {"arm_port", r.arm_wall_time_s}};
  j["plant"] = r.plant;
  if (r.plant_figures) j["drive_feedforward"] = r.drive_feedforward;
  j["last_plan_end_s"] = r.last_plan_end_s;
  j["max_speed_after_last_plan_end_rad_s"] = r.max_speed_after_last_plan_end;
  j["settle_after_last_plan_end_s"] = r.settle_after_last_plan_end_s;
  if (r.plant_figures) {
    const plant::PlantFigures& f = *r.plant_figures;
    nlohmann::json contacts = nlohmann::json::array();
    for (const plant::ContactEvent& e : f.contacts) {
      contacts.push_back({{"t_s", e.t_start_s},
                          {"t_end_s", e.t_end_s},
                          {"robot_link", e.robot_link},
                          {"human_part", e.human_part},
                          {"iso_region", safety::toString(e.region)},
                          {"peak_normal_force_n", e.peak_normal_force_n},
                          {"transient_force_n", e.transient_force_n},
                          {"clamping_force_n", e.clamping_force_n},
                          {"impulse_ns", e.impulse_ns},
                          {"normal_speed_at_touch_mps", e.normal_speed_at_touch_mps},
                          {"robot_normal_speed_at_touch_mps", e.robot_normal_speed_at_touch_mps},
                          {"robot_speed_at_touch_mps", e.robot_speed_at_touch_mps},
                          {"commanded_speed_at_touch_mps", e.commanded_speed_at_touch_mps},
                          {"human_initiated", e.humanInitiated()},
                          {"max_robot_speed_mps", e.max_robot_speed_mps},
                          {"moving", e.moving},
                          {"iso_verdict", safety::toString(e.iso.verdict)},
                          {"iso_transient_limit_n", e.iso.transient_limit_n},
                          {"iso_speed_limit_mps", e.iso.speed_limit_mps}});
    }
    j["contacts"] = contacts;
    j["contacts_while_moving"] = f.contacts_while_moving;
    j["contacts_while_plan_moving"] = f.contacts_while_plan_moving;
    j["human_initiated_contacts"] = f.contacts_at_rest;
    j["iso_ts_15066_violations"] = r.iso_ts_15066_violations;
    j["iso_ts_15066_exceedances_at_rest"] = f.iso_exceedances_at_rest;
    j["max_contact_force_while_moving_n"] = f.max_contact_force_while_moving_n;
    j["robot_effective_mass_kg"] = f.robot_effective_mass_kg;
    j["max_contact_force_n"] = f.max_contact_force_n;
    j["max_tracking_error_rad"] = f.max_tracking_error_rad;
    j["max_human_offset_m"] = f.max_human_offset_m;
    j["torque_saturated_steps"] = f.torque_saturated_steps;
    j["physics_steps"] = f.physics_steps;
    j["plans_rejected_by_executor"] = f.plans_rejected;
  } else {
    for (const char* k :
         {"contacts", "contacts_while_moving", "iso_ts_15066_violations", "max_contact_force_n",
          "max_tracking_error_rad", "torque_saturated_steps"}) {
      j[k] = nullptr;
    }
  }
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
std::string runTitle(const SimReport& r) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s: v_max %.2f m/s, d_max %.2f m, scenario %s, seed %u",
                r.behaviour.c_str(), r.vmax, r.dmax, r.scenario.c_str(), r.seed);
  return buf;
}
}  // namespace

nlohmann::json timePlotFigure(const std::string& path, const SimReport& r) {
  nlohmann::json t = nlohmann::json::array(), speed = nlohmann::json::array(),
                 clearance = nlohmann::json::array(), avoiding = nlohmann::json::array();
  for (const LogRow& row : r.log) {
    t.push_back(row.t);
    speed.push_back(row.ee_speed);
    clearance.push_back(std::isfinite(row.clearance) ? nlohmann::json(row.clearance) : nullptr);
    avoiding.push_back(row.avoiding);
  }
  return {{"kind", "timeline"},   {"out", plot::figureBase(path)},
          {"title", runTitle(r)}, {"vmax", r.vmax},
          {"d_safe", r.d_safe},   {"t", t},
          {"ee_speed", speed},    {"clearance", clearance},
          {"avoiding", avoiding}};
}

nlohmann::json speedDistanceSeries(const SimReport& r) {
  nlohmann::json d = nlohmann::json::array(), v = nlohmann::json::array(),
                 avoiding = nlohmann::json::array();
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    const LogRow& a = r.log[i - 1];
    const LogRow& b = r.log[i];
    if (!std::isfinite(a.clearance) || !std::isfinite(b.clearance)) continue;
    if (b.clearance > 0.6 || b.clearance >= a.clearance) continue;  // approaching only
    d.push_back(b.clearance);
    v.push_back(b.ee_speed);
    avoiding.push_back(b.avoiding);
  }
  char title[96];
  std::snprintf(title, sizeof(title), "%s (v_max %.2f m/s, d_max %.2f m)", r.behaviour.c_str(),
                r.vmax, r.dmax);
  return {{"id", r.behaviour}, {"title", title}, {"vmax", r.vmax},      {"dmax", r.dmax},
          {"distance", d},     {"speed", v},     {"avoiding", avoiding}};
}

nlohmann::json speedDistanceFigure(const std::string& path, const std::vector<SimReport>& runs,
                                   const std::string& title) {
  nlohmann::json series = nlohmann::json::array();
  for (const SimReport& r : runs) series.push_back(speedDistanceSeries(r));
  return {{"kind", "speed_distance"},
          {"out", plot::figureBase(path)},
          {"title", title},
          {"max_distance", 0.6},
          {"series", series}};
}

std::string writeTimePlot(const std::string& path, const SimReport& r) {
  if (r.log.empty()) return path + ": no time series to plot";
  return plot::drawFigures(nlohmann::json::array({timePlotFigure(path, r)}));
}

std::string writeSpeedDistancePlot(const std::string& path, const SimReport& r) {
  if (r.log.empty()) return path + ": no time series to plot";
  return plot::drawFigures(nlohmann::json::array(
      {speedDistanceFigure(path, {r}, "EE speed against hand distance while it approaches")}));
}

}  // namespace hri::sim
