// A straight segment flown from rest to rest with a trapezoidal speed profile:
// constant acceleration a to the cruise speed v, cruise, constant deceleration
// -a. When the segment is shorter than v^2 / a the cruise phase vanishes and
// the profile is a triangle peaking at sqrt(D a).
#pragma once
#include "common/geometry.hpp"
#include "trajectory/trajectory.hpp"

namespace ranav {

class TrapezoidalLine : public Trajectory {
 public:
  /// From `from` at time `t0` to `to`, under speed `v_max` and acceleration `a_max` (> 0).
  TrapezoidalLine(const Vec2& from, const Vec2& to, double t0, double v_max, double a_max);

  double start_time() const override { return t0_; }
  double end_time() const override { return t0_ + duration_; }
  TrajectoryPoint sample(double t) const override;

  /// Total time of the profile: D / v + v / a, or 2 sqrt(D / a) for a triangle.
  double duration() const { return duration_; }
  /// Distance travelled after `tau` seconds of the profile (clamped to [0, duration]).
  double distance_at(double tau) const;

 private:
  Vec2 from_, dir_ = Vec2::Zero();
  double length_ = 0.0, t0_ = 0.0, accel_ = 0.0;
  double peak_speed_ = 0.0;  // cruise speed, or the triangle's peak
  double t_accel_ = 0.0;     // duration of the acceleration (= deceleration) phase
  double t_cruise_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace ranav
