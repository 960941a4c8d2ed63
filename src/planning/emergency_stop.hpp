// The emergency stop of the local-planner FSM, in two forms: EGO-Planner's
// released code holds the current position (the reference stops dead and the
// tracking controller brakes as hard as the plant lets it), and a braking
// profile that respects a_max: constant deceleration a_max against the
// current velocity until rest.
#pragma once
#include "common/geometry.hpp"
#include "trajectory/trajectory.hpp"

namespace ranav {

/// Straight-line braking from a state at constant deceleration.
class BrakingTrajectory : public Trajectory {
 public:
  /// Brakes from position p and velocity v at time t0 with deceleration a_max > 0.
  BrakingTrajectory(const Vec2& p, const Vec2& v, double t0, double a_max);

  double start_time() const override { return t0_; }
  /// The time the robot comes to rest.
  double end_time() const override { return t0_ + duration_; }
  TrajectoryPoint sample(double t) const override;
  /// Where the robot comes to rest.
  Vec2 stop_position() const;

 private:
  Vec2 p0_, v0_, decel_;
  double t0_, duration_;
};

/// A braking profile from `now` (the reference the robot follows at time t).
TrajectoryPtr make_braking_trajectory(const TrajectoryPoint& now, double t, double a_max);

/// EGO's stop: a trajectory that holds `p` from time t on (a B-spline of six
/// identical control points; the tracking controller brakes as it can).
TrajectoryPtr make_hold_trajectory(const Vec2& p, double t);

}  // namespace ranav
