// The safety check of EGO-Planner's FSM (20 Hz): sample the part of the
// current trajectory still to come, up to a fraction of its duration (the
// whole remainder once the robot is past that fraction, as released), in the
// latest inflated occupancy grid, where a point outside the planner's map
// counts as blocked (released EGO's grid map says so for the check).
#pragma once
#include "common/params.hpp"
#include "planning/occupancy_lookup.hpp"
#include "trajectory/trajectory.hpp"

namespace ranav {

/// Parameters of the safety check.
struct SafetyCheckParams {
  double rate_hz = 20.0;                 // checks per simulated second
  double horizon_fraction = 2.0 / 3.0;   // fraction of the trajectory's duration checked (from its start)
  double sample_step_m = 0.05;           // spatial sampling step (half a map cell at 0.1 m)
  double sample_step_s = 0.01;           // s between samples instead, when > 0 (EGO: 0.01; 0: by distance)
  double emergency_time = 1.0;           // s: a collision closer than this stops the robot when replanning fails
  bool check_remainder = true;           // past horizon_fraction, check to the trajectory's end (EGO: yes)
  bool outside_map_blocked = true;       // a sample outside the planner's map is a collision (EGO: yes)
  bool in_every_state = true;            // also check while braking in EMERGENCY_STOP (EGO: yes)
  void describe(ParamTable& t);
};

/// What the check found.
struct SafetyVerdict {
  bool collision = false;
  double time = 0.0;  // absolute time of the first blocked sample
  Vec2 point = Vec2::Zero();
};

/// Samples `traj` from time `now` to start + horizon_fraction x duration (to
/// its end when `now` is past that and check_remainder is set) with about
/// sample_step_m between samples (from its speed bound `v_bound`), or every
/// sample_step_s when that is set.
SafetyVerdict check_trajectory(const Trajectory& traj, double now, double v_bound,
                               const OccupancyGrid& grid, const SafetyCheckParams& params);

}  // namespace ranav
