#pragma once
// MpcPlanSource: the host's planning pipeline as a transport::PlanSource, so the same object
// plans over the in-process loopback buses (hil's ClosedLoop) and over SocketCAN (host_run.cpp).
// Each plan starts from the plan the executor ACKNOWLEDGED, evaluated at the new plan's start
// (never from an unacknowledged one); before the first acknowledgement, from the arm's measured
// pose at rest. The human is seen only through the hand source (a simulated camera on a scenario,
// a recording or a live camera through perception) and forecast by the planning pipeline (as in
// `hri sim`).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <hri/transport/plan_source.hpp>

#include "hands/hand_input.hpp"
#include "link/run_config.hpp"
#include "pipeline/planning_pipeline.hpp"
#include "planning/task_reference.hpp"
#include "robot/robot_kinematics.hpp"

namespace hri::link {

// One planning cycle, for the report and the per-cycle trace (`hri run --trace FILE`).
struct PlanCycleRecord {
  double t = 0;             // scenario time of the plan's start, s
  double t_now = 0;         // scenario time when planning began, s
  double sent_late_ms = 0;  // when the plan was sent minus its start (> 0: ready after its start)
  bool retimed = false;     // a late plan from rest, re-timed to start after it is sent
  planning::PlanSource source = planning::PlanSource::kBraking;
  double ms = 0;  // planning time
  bool from_ack = false;
  std::uint32_t plan_id = 0;
  std::uint32_t base_id = 0;     // the acknowledged plan it starts from (0: measured state)
  bool reset = false;            // planner reset: the acknowledged plan was not the last one made
  bool replaced = false;         // the planner's plan did not continue the base: braking instead
  std::size_t frames_used = 0;   // camera frames seen when it was planned (frameTimesUs prefix)
  double detect_ms = 0;          // reading + perception of the frames new to this plan (wall)
  double started_before_ms = 0;  // a continued previous plan: it began this long before its start
  double start_qd_norm = 0;      // |q̇| of the state planned from, rad/s
  bool hand_present = false;     // the forecast the MPC saw: first and last sphere radius, m
  double hand_radius_first = 0, hand_radius_last = 0;
  planning::PlanCycleStats stats;
};

class MpcPlanSource : public transport::PlanSource {
 public:
  MpcPlanSource();
  ~MpcPlanSource() override;
  // Loads the robot, the planning pipeline and the scenario; false + error (naming what is
  // wrong) otherwise.
  bool init(const RunConfig& config, std::string& error);
  // The latest measured arm state (drive TPDOs): task progress and the very first plan use it.
  void setMeasured(const planning::JointState& s, bool valid) {
    measured_ = s;
    measured_valid_ = valid;
  }
  // Tick trigger: on the tick. Frame trigger: when a new camera frame has arrived (read here, and
  // observed), or Δt after the last plan without one.
  bool planDue(std::uint64_t now_us, bool tick_due) override;
  bool nextPlan(const transport::PlanRequest& request, JointPlan& out) override;
  std::uint64_t planningLatencyUs() const override;
  // Records when the plan goes out; a plan from rest with nothing acknowledged that would be
  // sent after its start is re-timed to start a lead after sending (see nextPlan's comment).
  void beforeSend(JointPlan& plan, std::uint64_t sent_us) override;
  // Testing: in loopback mode, a plan is sent fixed_us + factor × (measured planning time) after
  // its request, i.e. the host plans as slowly as an emulated VM (about 100× this machine).
  void setInjectedLatency(std::uint64_t fixed_us, double factor) {
    latency_fixed_us_ = fixed_us;
    latency_factor_ = factor;
  }
  // The per-cycle trace as CSV (one header line, one line per cycle); "" or an error.
  std::string writeTrace(const std::string& path) const;

  bool started() const { return started_; }
  // Scenario time (s) of an executor-clock instant; the scenario starts with the first plan.
  double scenarioTime(std::uint64_t t_us) const {
    return started_ && t_us > t0_us_ ? (t_us - t0_us_) * 1e-6 : 0.0;
  }
  // The hand's truth for the safety figures; null when it is not known (a live camera).
  const hands::HandScenario* truth() const { return truth_.get(); }
  const robot::RobotKinematics& kinematics() const { return kin_; }
  double dSafe() const { return pipeline_.bounds().d_safe; }
  int movesCompleted() const { return task_.movesCompleted(); }
  int plansMade() const { return static_cast<int>(cycles_.size()); }
  int plansFromAck() const { return from_ack_; }
  int plansNotAtRest() const { return not_at_rest_; }
  int infeasible() const { return infeasible_; }
  // Cycles whose acknowledged plan was not the last one made (lost, late or rejected): the
  // planner's own previous plan is then not what the arm plays, so it is reset.
  int plannerResets() const { return resets_; }
  // Plans whose start did not continue the acknowledged plan (the planner's shifted-previous
  // fallback after a reset or a skipped cycle), replaced by braking from the right state.
  int plansReplacedByBraking() const { return replaced_; }
  const std::vector<PlanCycleRecord>& cycles() const { return cycles_; }
  // Executor-clock time stamps of the camera frames seen so far, and how many of them the plan
  // `id` was made with (0 if unknown): the reaction latency figures (frame -> acknowledged plan).
  const std::vector<std::uint64_t>& frameTimesUs() const { return frame_us_; }
  std::size_t framesUsedBy(std::uint32_t plan_id) const;
  // Frame -> the plan made with it sent (ms, one entry per frame that reached a sent plan), and
  // the wall time of reading + perceiving each frame (ms).
  const std::vector<double>& frameToSendMs() const { return frame_to_send_ms_; }
  const std::vector<double>& detectMs() const { return detect_ms_; }
  // Camera frames perceived, and passed over unread because newer ones were due (host too slow).
  int cameraFramesRead() const { return static_cast<int>(frame_us_.size()); }
  int cameraFramesDropped() const { return camera_ ? camera_->framesDropped() : 0; }
  pipeline::PlanTrigger trigger() const { return cfg_.pipeline.trigger; }
  // End (executor clock) of the last plan made: no plan the executor may play lasts longer.
  std::uint64_t lastPlanEndUs() const { return last_end_us_; }

 private:
  RunConfig cfg_;
  robot::RobotKinematics kin_;
  pipeline::PlanningPipeline pipeline_;
  std::unique_ptr<hands::HandScenario> truth_;
  std::unique_ptr<hands::HandSource> camera_;
  planning::TaskReference task_;
  std::uint32_t next_id_ = 1;
  std::uint64_t t0_us_ = 0;
  bool started_ = false;
  planning::JointState measured_;
  bool measured_valid_ = false;
  std::vector<PlanCycleRecord> cycles_;
  std::vector<std::uint64_t> frame_us_;
  std::vector<double> frame_to_send_ms_, detect_ms_;
  std::size_t frames_sent_ = 0;  // frame_us_ prefix that reached a sent plan
  double pending_detect_ms_ = 0;
  std::uint64_t last_request_us_ = 0;
  // Reads every camera frame up to now_us; the number read.
  int readFrames(std::uint64_t now_us);
  // The steps of nextPlan: the state to plan from (the acknowledged plan at the new start, or
  // the measured pose at rest); task progress; the plan kept continuous with that state (else
  // braking from it), its start time returned; the cycle's record; the plan in contract form.
  planning::JointState startState(const transport::PlanRequest& req) const;
  void updateTask(const transport::PlanRequest& req, double t_now);
  std::uint64_t continuousStart(const transport::PlanRequest& req,
                                const planning::JointState& start,
                                const planning::PlanCycleStats& st, PlanTrajectory& traj,
                                PlanCycleRecord& rec);
  void recordCycle(const transport::PlanRequest& req, const planning::PlanCycleStats& st,
                   const planning::HandForecast& hand, const PlanTrajectory& traj,
                   PlanCycleRecord& rec);
  JointPlan contractPlan(const transport::PlanRequest& req, const PlanTrajectory& traj,
                         std::uint64_t plan_start_us);
  std::uint64_t last_end_us_ = 0;
  std::uint32_t last_made_id_ = 0;
  int resets_ = 0, replaced_ = 0;
  int from_ack_ = 0, not_at_rest_ = 0, infeasible_ = 0;
  std::uint64_t latency_fixed_us_ = 0;
  double latency_factor_ = 0;
  std::uint64_t last_start_us_ = 0;
  std::uint64_t last_lead_us_ = 0;
  bool last_from_rest_ = false;  // the plan just made starts from the measured pose at rest
};

}  // namespace hri::link
