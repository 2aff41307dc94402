#include "sim/campaign/campaign_runs.hpp"

#include "plant/drive_velocity_loop.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace hri::campaign {

nlohmann::json specJson(const CampaignSpec& spec) {
  nlohmann::json groups = nlohmann::json::array();
  for (const planning::Behaviour& b : spec.groups) {
    groups.push_back({{"id", b.id}, {"name", b.name}, {"vmax", b.v_max}, {"dmax", b.d_max}});
  }
  nlohmann::json j = {{"kind", spec.kind},
                      {"groups", groups},
                      {"runs_per_group", spec.runs_per_group},
                      {"duration_s", spec.duration_s},
                      {"predictor", spec.predictor},
                      {"weights", spec.weights},
                      {"trigger", pipeline::toString(spec.trigger)},
                      {"scenarios", spec.scenarios},
                      {"plant", spec.plant},
                      {"human", spec.human},
                      {"drive_feedforward", spec.drive_feedforward}};
  if (spec.kind == "sweep") {
    j["vmax_axis"] = spec.vmax_axis;
    j["dmax_axis"] = spec.dmax_axis;
  }
  return j;
}

bool specFromJson(const nlohmann::json& j, CampaignSpec& spec, std::string& error) {
  try {
    spec = CampaignSpec{};
    spec.kind = j.at("kind").get<std::string>();
    for (const nlohmann::json& g : j.at("groups")) {
      spec.groups.push_back({g.at("id").get<std::string>(), g.at("name").get<std::string>(),
                             g.at("vmax").get<double>(), g.at("dmax").get<double>()});
    }
    spec.runs_per_group = j.at("runs_per_group").get<int>();
    spec.duration_s = j.at("duration_s").get<double>();
    spec.predictor = j.at("predictor").get<std::string>();
    spec.weights = j.at("weights").get<std::string>();
    spec.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    spec.plant = j.value("plant", std::string("ideal"));  // specs written before the plant
    // Shard files written before the trigger existed planned on the tick.
    if (!pipeline::parsePlanTrigger(j.value("trigger", std::string("tick")), spec.trigger)) {
      error = "campaign spec: unknown trigger";
      return false;
    }
    spec.human = j.value("human", std::string("hand"));  // absent in specs written before
    // Specs written before the feed-forward existed ran the PI loop alone.
    spec.drive_feedforward = j.value("drive_feedforward", std::string("none"));
    if (spec.kind == "sweep") {
      spec.vmax_axis = j.at("vmax_axis").get<std::vector<double>>();
      spec.dmax_axis = j.at("dmax_axis").get<std::vector<double>>();
    }
  } catch (const nlohmann::json::exception& e) {
    error = std::string("campaign spec: ") + e.what();
    return false;
  }
  plant::DriveFeedforward ff{};
  if (!plant::parseDriveFeedforward(spec.drive_feedforward, ff)) {
    error = "campaign spec: unknown drive_feedforward '" + spec.drive_feedforward + "'";
    return false;
  }
  if (!sim::isPlantName(spec.plant)) {
    error = "campaign spec: unknown plant '" + spec.plant + "'";
    return false;
  }
  if (spec.groups.empty() || spec.runs_per_group < 1 || spec.scenarios.empty()) {
    error = "campaign spec: no groups, runs or scenarios";
    return false;
  }
  return true;
}

bool parseShard(const std::string& text, Shard& shard, std::string& error) {
  const std::size_t slash = text.find('/');
  auto number = [](const std::string& s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
  };
  Shard s;
  if (slash == std::string::npos || !number(text.substr(0, slash), s.k) ||
      !number(text.substr(slash + 1), s.n) || s.n < 1 || s.n > 100000 || s.k < 1 || s.k > s.n) {
    error = "--shard: expected K/N with 1 <= K <= N <= 100000, got '" + text + "'";
    return false;
  }
  shard = s;
  return true;
}

RunRecord recordFromReport(const sim::SimReport& r, int group, int run) {
  RunRecord rec;
  rec.group = group;
  rec.run = run;
  rec.seed = r.seed;
  rec.scenario = r.scenario;
  rec.collision_substeps_while_moving = r.collisions_while_moving;
  rec.contact_substeps_at_rest = r.contacts_at_rest;
  rec.joint_limit_violations = r.joint_limit_violations;
  rec.joint_limit_violations_pushed = r.joint_limit_violations_pushed;
  rec.plans = r.plans;
  rec.plans_not_at_rest = r.plans_not_at_rest;
  rec.infeasible_steps = r.infeasible_steps;
  rec.fixed_part_stops = r.fixed_part_stops;
  rec.mpc_infeasible = r.mpc_infeasible;
  rec.mpc_infeasible_certified = r.mpc_infeasible_certified;
  rec.moves = r.tasks_completed;
  rec.task_time_per_move_s = r.task_time_s;
  rec.min_clearance_m = r.min_distance_m;
  if (r.first_deviation_distance_m && std::isfinite(*r.first_deviation_distance_m)) {
    rec.first_deviation_m = *r.first_deviation_distance_m;
  }
  if (r.peak_ee_speed_during_avoidance_mps > 0 && r.nominal_ee_speed_mps > 0) {
    rec.peak_over_nominal_speed = r.peak_ee_speed_during_avoidance_mps / r.nominal_ee_speed_mps;
  }
  rec.mpc_p99_ms = r.mpc_p99_ms;
  rec.mpc_max_ms = r.mpc_max_ms;
  if (r.plant_figures) {
    rec.contacts = static_cast<int>(r.plant_figures->contacts.size());
    rec.contacts_while_moving = r.plant_figures->contacts_while_moving;
    rec.iso_ts_15066_violations = r.iso_ts_15066_violations;
    rec.human_initiated_contacts = r.plant_figures->contacts_at_rest;
    rec.contacts_while_plan_moving = r.plant_figures->contacts_while_plan_moving;
    rec.max_contact_force_n = r.plant_figures->max_contact_force_n;
    rec.max_contact_force_while_moving_n = r.plant_figures->max_contact_force_while_moving_n;
    rec.max_tracking_error_rad = r.plant_figures->max_tracking_error_rad;
    rec.torque_saturated_steps = r.plant_figures->torque_saturated_steps;
  }
  rec.has_arm = r.has_arm;
  for (std::size_t p = 0; p < rec.part_min_clearance_m.size(); ++p) {
    rec.part_collision_substeps_while_moving[p] = r.parts[p].collisions_while_moving;
    rec.part_min_clearance_m[p] = r.parts[p].min_clearance_m;
  }
  return rec;
}

nlohmann::json recordJson(const RunRecord& rec) {
  auto optional = [](double v, bool present) {
    return present ? nlohmann::json(v) : nlohmann::json();
  };
  nlohmann::json j = {
      {"group", rec.group},
      {"run", rec.run},
      {"seed", rec.seed},
      {"scenario", rec.scenario},
      {"collision_substeps_while_moving", rec.collision_substeps_while_moving},
      {"contact_substeps_at_rest", rec.contact_substeps_at_rest},
      {"joint_limit_violations", rec.joint_limit_violations},
      {"plans", rec.plans},
      {"plans_not_at_rest", rec.plans_not_at_rest},
      {"infeasible_steps", rec.infeasible_steps},
      {"fixed_part_stops", rec.fixed_part_stops},
      {"mpc_infeasible", rec.mpc_infeasible},
      {"mpc_infeasible_certified", rec.mpc_infeasible_certified},
      {"moves", rec.moves},
      {"task_time_per_move_s", rec.task_time_per_move_s},
      {"min_clearance_m", optional(rec.min_clearance_m, std::isfinite(rec.min_clearance_m))},
      {"first_deviation_m", optional(rec.first_deviation_m, rec.first_deviation_m >= 0)},
      {"peak_over_nominal_speed",
       optional(rec.peak_over_nominal_speed, rec.peak_over_nominal_speed >= 0)},
      {"contacts", rec.contacts},
      {"contacts_while_moving", rec.contacts_while_moving},
      {"iso_ts_15066_violations", rec.iso_ts_15066_violations},
      {"human_initiated_contacts", rec.human_initiated_contacts},
      {"contacts_while_plan_moving", rec.contacts_while_plan_moving},
      {"joint_limit_violations_pushed_by_human", rec.joint_limit_violations_pushed},
      {"max_contact_force_n", rec.max_contact_force_n},
      {"max_contact_force_while_moving_n", rec.max_contact_force_while_moving_n},
      {"max_tracking_error_rad", rec.max_tracking_error_rad},
      {"torque_saturated_steps", rec.torque_saturated_steps},
      {"timing", {{"mpc_p99_ms", rec.mpc_p99_ms}, {"mpc_max_ms", rec.mpc_max_ms}}}};

  if (rec.has_arm) {
    nlohmann::json clearance = nlohmann::json::array();
    for (double c : rec.part_min_clearance_m) clearance.push_back(optional(c, std::isfinite(c)));
    j["arm"] = {{"collision_substeps_while_moving", rec.part_collision_substeps_while_moving},
                {"min_clearance_m", clearance}};
  }
  return j;
}

bool recordFromJson(const nlohmann::json& j, RunRecord& rec, std::string& error) {
  try {
    auto optional = [&](const char* key, double absent) {
      const nlohmann::json& v = j.at(key);
      return v.is_null() ? absent : v.get<double>();
    };
    rec.group = j.at("group").get<int>();
    rec.run = j.at("run").get<int>();
    rec.seed = j.at("seed").get<unsigned>();
    rec.scenario = j.at("scenario").get<std::string>();
    rec.collision_substeps_while_moving = j.at("collision_substeps_while_moving").get<int>();
    rec.contact_substeps_at_rest = j.at("contact_substeps_at_rest").get<int>();
    rec.joint_limit_violations = j.at("joint_limit_violations").get<int>();
    rec.plans = j.at("plans").get<int>();
    rec.plans_not_at_rest = j.at("plans_not_at_rest").get<int>();
    rec.infeasible_steps = j.at("infeasible_steps").get<int>();
    rec.fixed_part_stops = j.value("fixed_part_stops", 0);  // shards written before they existed
    rec.mpc_infeasible = j.value("mpc_infeasible", 0);
    rec.mpc_infeasible_certified = j.value("mpc_infeasible_certified", 0);
    rec.moves = j.at("moves").get<int>();
    rec.task_time_per_move_s = j.at("task_time_per_move_s").get<double>();
    rec.min_clearance_m = optional("min_clearance_m", INFINITY);
    rec.first_deviation_m = optional("first_deviation_m", -1.0);
    rec.peak_over_nominal_speed = optional("peak_over_nominal_speed", -1.0);
    rec.mpc_p99_ms = j.at("timing").at("mpc_p99_ms").get<double>();
    rec.mpc_max_ms = j.at("timing").at("mpc_max_ms").get<double>();
    // Records written before the physics plant have none of these (ideal arm: zero).
    rec.contacts = j.value("contacts", 0);
    rec.contacts_while_moving = j.value("contacts_while_moving", 0);
    rec.iso_ts_15066_violations = j.value("iso_ts_15066_violations", 0);
    rec.human_initiated_contacts = j.value("human_initiated_contacts", 0);
    rec.contacts_while_plan_moving = j.value("contacts_while_plan_moving", 0);
    rec.joint_limit_violations_pushed = j.value("joint_limit_violations_pushed_by_human", 0);
    rec.max_contact_force_n = j.value("max_contact_force_n", 0.0);
    rec.max_contact_force_while_moving_n = j.value("max_contact_force_while_moving_n", 0.0);
    rec.max_tracking_error_rad = j.value("max_tracking_error_rad", 0.0);
    rec.torque_saturated_steps = j.value("torque_saturated_steps", 0L);
    rec.has_arm = j.contains("arm");
    if (rec.has_arm) {
      const nlohmann::json& arm = j.at("arm");
      const auto moving = arm.at("collision_substeps_while_moving").get<std::vector<int>>();
      const nlohmann::json& clearance = arm.at("min_clearance_m");
      if (moving.size() != rec.part_min_clearance_m.size() ||
          clearance.size() != rec.part_min_clearance_m.size()) {
        error = "run record: arm: expected one entry per arm part";
        return false;
      }
      for (std::size_t p = 0; p < moving.size(); ++p) {
        rec.part_collision_substeps_while_moving[p] = moving[p];
        rec.part_min_clearance_m[p] =
            clearance[p].is_null() ? INFINITY : clearance[p].get<double>();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    error = std::string("run record: ") + e.what();
    return false;
  }
  return true;
}

namespace {
// fn(i) for i in [0, count) on `threads` workers.
template <typename Fn>
void parallelFor(std::size_t count, int threads, Fn fn) {
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < count; i = next++) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

sim::SimConfig configFor(const CampaignSpec& spec, int group) {
  sim::SimConfig cfg = sim::defaultSimConfig();
  cfg.behaviour = spec.groups[static_cast<std::size_t>(group)];
  cfg.duration_s = spec.duration_s;
  cfg.predictor = spec.predictor;
  cfg.weights_path = spec.weights;
  cfg.plant = spec.plant;
  cfg.trigger = spec.trigger;
  cfg.human = spec.human;
  plant::parseDriveFeedforward(spec.drive_feedforward, cfg.drive_feedforward);  // checked on load
  return cfg;
}
}  // namespace

bool runShard(const CampaignSpec& spec, const Shard& shard, int threads,
              std::vector<RunRecord>& records, std::string& error) {
  const long per_group = spec.runs_per_group;
  const long total = per_group * static_cast<long>(spec.groups.size());
  std::vector<long> owned;
  for (long g = shard.k - 1; g < total; g += shard.n) owned.push_back(g);
  // The path without a hand, once per group this shard touches: the reference for the first
  // deviation (deterministic, so every shard computes the same one).
  std::vector<int> groups;
  for (long g : owned) {
    const int group = static_cast<int>(g / per_group);
    if (groups.empty() || groups.back() != group) groups.push_back(group);
  }
  std::map<int, sim::NominalRun> nominal;
  std::mutex mu;
  parallelFor(groups.size(), threads, [&](std::size_t i) {
    sim::SimConfig cfg = configFor(spec, groups[i]);
    cfg.seed = 1000;
    sim::NominalRun n = sim::runNominal(cfg);
    std::lock_guard<std::mutex> lock(mu);
    nominal[groups[i]] = std::move(n);
  });
  records.assign(owned.size(), RunRecord{});
  std::string first_error;
  parallelFor(owned.size(), threads, [&](std::size_t i) {
    const int group = static_cast<int>(owned[i] / per_group);
    const int run = static_cast<int>(owned[i] % per_group);
    sim::SimConfig cfg = configFor(spec, group);
    cfg.seed = static_cast<unsigned>(1000 + run);
    const std::string& scenario =
        spec.scenarios[static_cast<std::size_t>(run) % spec.scenarios.size()];
    const sim::NominalRun& n = nominal.at(group);
    sim::SimReport r;
    try {  // an exception in a worker thread would terminate: report it as the run's error
      r = sim::runSimulation(cfg, scenario, &n.ee, n.peak_speed);
    } catch (const std::exception& e) {
      r.error = std::string("unexpected exception: ") + e.what();
    }
    if (!r.error.empty()) {
      std::lock_guard<std::mutex> lock(mu);
      if (first_error.empty()) first_error = r.error;
      return;
    }
    records[i] = recordFromReport(r, group, run);
  });
  if (!first_error.empty()) {
    error = first_error;
    return false;
  }
  return true;
}

}  // namespace hri::campaign
