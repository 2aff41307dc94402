#include "sim/campaign/campaign_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/campaign/binomial_interval.hpp"

namespace hri::campaign {

namespace {
nlohmann::json median(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json summariseGroup(const planning::Behaviour& b, const std::vector<RunRecord>& runs,
                              std::optional<long> runs_needed) {
  long unsafe = 0, collided = 0, contact = 0, coll_substeps = 0, contact_substeps = 0;
  long limits = 0, not_rest = 0, infeasible = 0, plans = 0, moves = 0;
  long fixed_stops = 0, mpc_infeasible = 0, mpc_certified = 0;
  long contacts = 0, contacts_moving = 0, iso_violations = 0, saturated = 0;
  long human_initiated = 0, limits_pushed = 0, contacts_plan_moving = 0;
  double max_force = 0.0, max_force_moving = 0.0, max_tracking = 0.0;
  double move_time = 0.0, min_clearance = INFINITY, mpc_max = 0.0;
  std::vector<double> run_min, deviation, speed_ratio, mpc_p99;
  nlohmann::json unsafe_list = nlohmann::json::array();
  // The true arm per part: runs with a contact while moving, substeps, smallest clearance.
  constexpr int P = human::kArmParts;
  std::array<long, P> part_runs{}, part_substeps{};
  std::array<double, P> part_min{};
  part_min.fill(INFINITY);
  bool has_arm = false;
  for (const RunRecord& r : runs) {
    if (!r.has_arm) continue;
    has_arm = true;
    for (int p = 0; p < P; ++p) {
      part_runs[p] += r.part_collision_substeps_while_moving[p] > 0;
      part_substeps[p] += r.part_collision_substeps_while_moving[p];
      part_min[p] = std::min(part_min[p], r.part_min_clearance_m[p]);
    }
  }
  for (const RunRecord& r : runs) {  // in run order: sums are reproducible to the last bit
    unsafe += r.unsafe();
    collided += r.collision_substeps_while_moving > 0;
    contact += r.collision_substeps_while_moving + r.contact_substeps_at_rest > 0;
    coll_substeps += r.collision_substeps_while_moving;
    contact_substeps += r.contact_substeps_at_rest;
    limits += r.joint_limit_violations;
    not_rest += r.plans_not_at_rest;
    infeasible += r.infeasible_steps;
    fixed_stops += r.fixed_part_stops;
    mpc_infeasible += r.mpc_infeasible;
    mpc_certified += r.mpc_infeasible_certified;
    plans += r.plans;
    moves += r.moves;
    move_time += r.task_time_per_move_s * r.moves;
    min_clearance = std::min(min_clearance, r.min_clearance_m);
    if (std::isfinite(r.min_clearance_m)) run_min.push_back(r.min_clearance_m);
    if (r.first_deviation_m >= 0) deviation.push_back(r.first_deviation_m);
    if (r.peak_over_nominal_speed >= 0) speed_ratio.push_back(r.peak_over_nominal_speed);
    mpc_p99.push_back(r.mpc_p99_ms);
    mpc_max = std::max(mpc_max, r.mpc_max_ms);
    contacts += r.contacts;
    contacts_moving += r.contacts_while_moving;
    iso_violations += r.iso_ts_15066_violations;
    human_initiated += r.human_initiated_contacts;
    contacts_plan_moving += r.contacts_while_plan_moving;
    limits_pushed += r.joint_limit_violations_pushed;
    saturated += r.torque_saturated_steps;
    max_force = std::max(max_force, r.max_contact_force_n);
    max_force_moving = std::max(max_force_moving, r.max_contact_force_while_moving_n);
    max_tracking = std::max(max_tracking, r.max_tracking_error_rad);
    if (r.unsafe()) unsafe_list.push_back({{"seed", r.seed}, {"scenario", r.scenario}});
  }
  const long n = static_cast<long>(runs.size());
  nlohmann::json j = {
      {"id", b.id},
      {"vmax", b.v_max},
      {"dmax", b.d_max},
      {"runs", n},
      {"unsafe_runs", failureStats(unsafe, n)},
      {"collision_while_moving_runs", failureStats(collided, n)},
      {"contact_runs", failureStats(contact, n)},
      {"collision_substeps_while_moving", coll_substeps},
      {"contact_substeps_at_rest", contact_substeps},
      {"joint_limit_violations", limits},
      {"plans_not_at_rest", not_rest},
      {"min_clearance_m", std::isfinite(min_clearance) ? nlohmann::json(min_clearance) : nullptr},
      {"median_run_min_clearance_m", median(run_min)},
      {"moves_completed", moves},
      {"task_time_per_move_s", moves > 0 ? nlohmann::json(move_time / moves) : nullptr},
      {"runs_with_deviation", deviation.size()},
      {"first_deviation_median_m", median(deviation)},
      {"runs_with_avoidance", speed_ratio.size()},
      {"peak_over_nominal_speed_median", median(speed_ratio)},
      {"infeasible_share", plans > 0 ? static_cast<double>(infeasible) / plans : 0.0},
      {"fixed_part_stop_share", plans > 0 ? static_cast<double>(fixed_stops) / plans : 0.0},
      {"mpc_infeasible",
       {{"verdicts", mpc_infeasible}, {"with_certificate_that_checks", mpc_certified}}},
      {"contacts", contacts},
      {"contacts_while_moving", contacts_moving},
      {"iso_ts_15066_violations", iso_violations},
      {"human_initiated_contacts", human_initiated},
      {"contacts_while_plan_moving", contacts_plan_moving},
      {"joint_limit_violations_pushed_by_human", limits_pushed},
      {"max_contact_force_n", max_force},
      {"max_contact_force_while_moving_n", max_force_moving},
      {"max_tracking_error_rad", max_tracking},
      {"torque_saturated_steps", saturated},
      {"unsafe_run_list", unsafe_list},
      {"timing", {{"mpc_p99_ms_median_run", median(mpc_p99)}, {"mpc_max_ms", mpc_max}}}};
  if (has_arm) {
    nlohmann::json arm;
    for (int p = 0; p < P; ++p) {
      arm[human::toString(static_cast<human::ArmPart>(p))] = {
          {"collision_while_moving_runs", failureStats(part_runs[p], n)},
          {"collision_substeps_while_moving", part_substeps[p]},
          {"min_clearance_m", std::isfinite(part_min[p]) ? nlohmann::json(part_min[p]) : nullptr}};
    }
    j["true_arm"] = arm;
  }
  if (runs_needed) {
    j["more_runs_for_target_bound"] =
        unsafe == 0 ? nlohmann::json(std::max(0L, *runs_needed - n)) : nullptr;
  }
  return j;
}
}  // namespace

nlohmann::json failureStats(long count, long runs) {
  const Interval ci = clopperPearson(count, runs, 0.95);
  return {{"count", count},
          {"runs", runs},
          {"rate", static_cast<double>(count) / static_cast<double>(runs)},
          {"ci95", {ci.lo, ci.hi}},
          {"upper95_one_sided", clopperPearsonUpper(count, runs, 0.95)}};
}

nlohmann::json buildReport(const CampaignSpec& spec, std::vector<RunRecord> records,
                           std::optional<double> target_bound) {
  std::sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) {
    return a.group != b.group ? a.group < b.group : a.run < b.run;
  });
  std::optional<long> needed;
  nlohmann::json report = {{"kind", spec.kind}, {"spec", specJson(spec)}};
  report["statistics"] =
      "per group: count of runs with the event, rate = count / runs, ci95 = two-sided 95 % "
      "Clopper-Pearson interval (for 0 events its upper end is 1 - 0.025^(1/n)), "
      "upper95_one_sided = one-sided 95 % Clopper-Pearson upper bound (for 0 events "
      "1 - 0.05^(1/n), about 3/n). Unsafe run: a collision while moving, a joint-limit violation "
      "or a plan not ending at rest.";
  if (target_bound) {
    needed = runsForZeroFailureBound(*target_bound, 0.95);
    report["target_bound"] = {
        {"bound", *target_bound},
        {"runs_needed_without_failure_one_sided95", *needed},
        {"runs_needed_without_failure_two_sided95", runsForZeroFailureBound(*target_bound, 0.975)}};
  }
  nlohmann::json groups = nlohmann::json::array();
  auto begin = records.begin();
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    auto end = std::find_if(begin, records.end(),
                            [&](const RunRecord& r) { return r.group != static_cast<int>(g); });
    groups.push_back(summariseGroup(spec.groups[g], std::vector<RunRecord>(begin, end), needed));
    begin = end;
  }
  report[spec.kind == "sweep" ? "cells" : "behaviours"] = groups;
  return report;
}

nlohmann::json withoutTiming(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("timing");
    for (auto it = j.begin(); it != j.end(); ++it) *it = withoutTiming(*it);
  } else if (j.is_array()) {
    for (nlohmann::json& value : j) value = withoutTiming(value);
  }
  return j;
}

}  // namespace hri::campaign
