// EGO-Planner's global reference: the start-goal line cut into pieces of at
// most 4 m, timed at v_max with the first and last piece given twice the
// time, and joined by a minimum-snap trajectory of quintic pieces (one quintic
// when there is a single piece, whose time is then doubled twice, as
// released). The FSM takes the local target's velocity from it; positions
// stay on the line, so only the speed along the line is kept here.
#pragma once
#include <vector>

#include "common/geometry.hpp"

namespace ranav {

/// The speed profile s(t) along the start-goal line of EGO's global reference.
class GlobalReference {
 public:
  /// From `start` (speed v0 and acceleration a0 along the line) to `goal`, at rest there.
  GlobalReference(const Vec2& start, const Vec2& goal, double v_max, double v0 = 0.0,
                  double a0 = 0.0);

  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  /// Distance along the line at time t (clamped to [0, duration]).
  double distance(double t) const { return eval(t, 0); }
  /// Speed along the line at time t.
  double speed(double t) const { return eval(t, 1); }
  /// The velocity where the reference first reaches `s` along the line,
  /// searched as released (steps of `t_step` from the start).
  Vec2 velocity_at_distance(double s, double t_step) const;
  /// The total snap cost of the profile (for tests of its optimality).
  double snap_cost() const;
  /// The waypoints' speeds and accelerations (interior ones are the optimum).
  const std::vector<double>& waypoint_speeds() const { return v_; }
  const std::vector<double>& waypoint_accelerations() const { return a_; }

 private:
  double eval(double t, int derivative) const;

  Vec2 dir_ = Vec2::UnitX();
  std::vector<double> t_;  // piece end times (t_[0] = 0)
  std::vector<double> s_, v_, a_;  // at the waypoints
};

/// The snap cost of one quintic piece of duration T between the states
/// (s0, v0, a0) and (s1, v1, a1).
double quintic_snap_cost(double T, double s0, double v0, double a0, double s1, double v1, double a1);

/// One axis of a two-piece minimum-snap polynomial through a via point (EGO's
/// random retry): the speed v1 and acceleration a1 at the via s1 that minimise
/// the snap of the quintics of durations T1 and T2 from (s0, v0, a0) through
/// s1 to (s2, v2, a2).
void min_snap_via(double T1, double T2, double s0, double v0, double a0, double s1, double s2,
                  double v2, double a2, double& v1, double& a1);

}  // namespace ranav
