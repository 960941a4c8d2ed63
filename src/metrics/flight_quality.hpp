// How the robot flew, from the executed states of one trial (the record's
// "how it flew" fields): path length over the straight-line distance, flight
// time over the minimum time under the limits, the integral of squared jerk,
// and lateral reversals per 10 m (sign changes, outside a dead band, of the
// velocity across the start-goal line).
#pragma once
#include <nlohmann/json.hpp>

#include "common/geometry.hpp"

namespace ranav {

/// Time to fly `distance` metres from rest at a_max up to v_max and on at
/// v_max (no stop at the end): the least any planner can take.
double min_flight_time(double distance, double v_max, double a_max);

class FlightQuality {
 public:
  /// `dt`: the fixed step between states; `dead_band`: lateral speed (m/s)
  /// below which the direction across the line counts as unchanged.
  FlightQuality(const Vec2& start, const Vec2& goal, double dt, double dead_band);

  /// The robot's velocity over the next step, once per step from the first
  /// (the robot starts at rest with zero acceleration).
  void add_velocity(const Vec2& v);

  /// Sign changes of the lateral velocity so far.
  int lateral_reversals() const { return reversals_; }
  /// Sum over steps of |jerk|^2 dt (m^2/s^5); jerk is the change of the
  /// step's acceleration over dt, so a jump of the acceleration by da in one
  /// step counts da^2 / dt.
  double jerk_squared_integral() const { return jerk_sq_; }

  /// The record fields: path_ratio, time_ratio (flight_s over the minimum
  /// time to within goal_tolerance), jerk_sq_integral,
  /// lateral_reversals_per_10m (0 for a path shorter than 1 mm).
  nlohmann::json to_json(double path_length_m, double flight_s, double v_max, double a_max,
                         double goal_tolerance) const;

 private:
  Vec2 start_, across_;  // across_: unit normal of the start-goal line
  double distance_, dt_, dead_band_;
  Vec2 v_prev_ = Vec2::Zero(), a_prev_ = Vec2::Zero();
  int side_ = 0;  // sign of the lateral velocity last seen outside the dead band
  int reversals_ = 0;
  double jerk_sq_ = 0.0;
};

}  // namespace ranav
