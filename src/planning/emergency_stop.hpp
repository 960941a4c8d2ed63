// The emergency stop of the local-planner FSM. EGO-Planner's released code
// stops by holding the current position (an infinite deceleration); a
// physical stop must respect a_max, so this is a braking profile: constant
// deceleration a_max against the current velocity until rest.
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

}  // namespace ranav
