#pragma once
// What a physics plant measures of a run: every robot-human contact (one event per robot link and
// human body part, from first touch to separation) and how well the drives followed the plans.
// Plain data, no MuJoCo types: the simulator's report and the campaign use it.
#include <string>
#include <vector>

#include "safety/iso_ts_15066.hpp"

namespace hri::plant {

// A robot point moving faster than this at first touch is "moving" (issue 14's threshold).
inline constexpr double kMovingContactSpeedMps = 0.01;
// After a touch, the arm's measured motion may be the person's push for this long: a contact
// that opens within it is judged from the commanded motion alone (docs/physics.md, "Moving").
inline constexpr double kPushMemoryS = 0.5;

struct ContactEvent {
  double t_start_s = 0, t_end_s = 0;  // run time of first touch and of the last step in contact
  std::string robot_link;             // MuJoCo body of the robot geom ("panda_link5")
  std::string human_part;             // human geom's body part ("hand", "forearm", ...)
  safety::BodyRegion region = safety::BodyRegion::kHandFingers;
  double peak_normal_force_n = 0;        // max over the event of the summed normal forces
  double transient_force_n = 0;          // ... over its first safety::kTransientWindowS
  double clamping_force_n = 0;           // ... after that (0 if it ended sooner)
  double impulse_ns = 0;                 // integral of the normal force over the event
  double normal_speed_at_touch_mps = 0;  // approach speed along the contact normal (> 0: closing)
  double robot_normal_speed_at_touch_mps = 0;  // the robot's own part of it (the person's removed)
  double robot_speed_at_touch_mps = 0;  // |velocity| of the robot's material point at the contact
  // |J(q) qd_plan| at the contact point: the speed the plan (the executor's reference) gives
  // that point at first touch, whatever pushes the arm.
  double commanded_speed_at_touch_mps = 0;
  double max_robot_speed_mps = 0;  // measured, max over the event
  // The robot's OWN motion at first touch: commanded_speed_at_touch_mps > kMovingContactSpeedMps,
  // or robot_speed_at_touch_mps > it with no touch in the kPushMemoryS before (drive lag and
  // ring-out are the robot's own motion; motion right after a touch may be the push).
  bool moving = false;
  // The robot at rest at first touch: the person moved into it (counted apart, not judged as PFL).
  bool humanInitiated() const { return !moving; }
  // ISO/TS 15066 Annex A verdict (safety::judge) of every contact; it counts as a violation only
  // when the robot was moving (power and force limiting is about the robot's motion).
  safety::Judgement iso;
};

struct PlantFigures {
  std::vector<ContactEvent> contacts;
  int contacts_while_moving = 0;  // robot-initiated (ContactEvent::moving)
  int contacts_at_rest = 0;       // human-initiated: the robot at rest at first touch
  // ... of contacts_while_moving, those whose plan moved the contact point > 0.01 m/s (the rest:
  // the arm's measured motion only, e.g. ringing out after a brake with the plan at rest).
  int contacts_while_plan_moving = 0;
  int iso_ts_15066_violations = 0;     // contacts while moving whose verdict is not ok
  int iso_exceedances_at_rest = 0;     // contacts at rest over the limits (not PFL violations)
  double robot_effective_mass_kg = 0;  // m_R of ISO/TS 15066 A.3: half the moving mass
  double max_contact_force_n = 0;      // over every contact
  double max_contact_force_while_moving_n = 0;
  double max_tracking_error_rad = 0;  // max over joints and steps |q_measured - q_plan|
  // The yielding person: max distance of a part's centre from its scripted pose (0: kinematic).
  double max_human_offset_m = 0;
  long torque_saturated_steps = 0;  // physics steps in which some joint's torque was clipped
  long physics_steps = 0;
  int plans_rejected = 0;  // by the executor's validation
};

}  // namespace hri::plant
