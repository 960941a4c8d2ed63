#include "planning/safety_check.hpp"

#include <algorithm>
#include <cmath>

namespace ranav {

void SafetyCheckParams::describe(ParamTable& t) {
  t.add("safety_rate_hz", rate_hz, "safety checks per second (EGO: 20)", 0.1, 1000);
  t.add("safety_horizon_fraction", horizon_fraction,
        "fraction of the trajectory checked, from its start (EGO: 2/3)", 0.01, 1);
  t.add("safety_sample_step", sample_step_m, "spacing of the check's samples [m]", 1e-3, 1);
  t.add("safety_sample_step_s", sample_step_s,
        "time between the check's samples [s], replacing safety_sample_step when > 0 (EGO: 0.01)", 0,
        1);
  t.add("emergency_time", emergency_time,
        "a collision this close [s] stops the robot when replanning fails (EGO: 1.0)", 0, 100);
  t.add("safety_check_remainder", check_remainder,
        "once past safety_horizon_fraction, check the trajectory to its end (EGO: true)");
  t.add("safety_outside_map_blocked", outside_map_blocked,
        "a sample outside the planner's map counts as a collision (EGO: true)");
  t.add("safety_in_every_state", in_every_state,
        "the check also runs while braking in EMERGENCY_STOP (EGO: true)");
}

SafetyVerdict check_trajectory(const Trajectory& traj, double now, double v_bound,
                               const OccupancyGrid& grid, const SafetyCheckParams& params) {
  SafetyVerdict out;
  const double t0 = std::max(now, traj.start_time());
  double t1 = traj.start_time() + params.horizon_fraction * (traj.end_time() - traj.start_time());
  if (t1 <= t0 && params.check_remainder) t1 = traj.end_time();
  if (t1 <= t0) return out;
  const double dt = params.sample_step_s > 0.0 ? params.sample_step_s
                                               : params.sample_step_m / std::max(v_bound, 1e-3);
  const int n = static_cast<int>(std::ceil((t1 - t0) / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(t0 + i * dt, t1);
    const Vec2 p = traj.sample_position(t);
    const Cell c = grid.world_to_cell(p);
    if (grid.in_bounds(c) ? grid[c] != 0 : params.outside_map_blocked) {
      out.collision = true;
      out.time = t;
      out.point = p;
      return out;
    }
  }
  return out;
}

}  // namespace ranav
