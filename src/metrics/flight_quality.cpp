#include "metrics/flight_quality.hpp"

#include <algorithm>
#include <cmath>

namespace ranav {

double min_flight_time(double distance, double v_max, double a_max) {
  const double s = std::max(0.0, distance);
  const double ramp = v_max * v_max / (2.0 * a_max);
  if (s <= ramp) return std::sqrt(2.0 * s / a_max);
  return v_max / a_max + (s - ramp) / v_max;
}

FlightQuality::FlightQuality(const Vec2& start, const Vec2& goal, double dt, double dead_band)
    : start_(start), distance_((goal - start).norm()), dt_(dt), dead_band_(dead_band) {
  const Vec2 u = distance_ > 0.0 ? Vec2((goal - start) / distance_) : Vec2(1.0, 0.0);
  across_ = Vec2(-u.y(), u.x());
}

void FlightQuality::add_velocity(const Vec2& v) {
  const Vec2 a = (v - v_prev_) / dt_;
  jerk_sq_ += ((a - a_prev_) / dt_).squaredNorm() * dt_;
  v_prev_ = v;
  a_prev_ = a;
  const double lateral = v.dot(across_);
  const int side = lateral > dead_band_ ? 1 : lateral < -dead_band_ ? -1 : 0;
  if (side != 0) {
    if (side_ != 0 && side != side_) ++reversals_;
    side_ = side;
  }
}

nlohmann::json FlightQuality::to_json(double path_length_m, double flight_s, double v_max, double a_max,
                                      double goal_tolerance) const {
  const double t_min = min_flight_time(distance_ - goal_tolerance, v_max, a_max);
  return {{"path_ratio", distance_ > 0.0 ? path_length_m / distance_ : 0.0},
          {"time_ratio", t_min > 0.0 ? flight_s / t_min : 0.0},
          {"jerk_sq_integral", jerk_sq_},
          {"lateral_reversals_per_10m", path_length_m > 1e-3 ? 10.0 * reversals_ / path_length_m : 0.0}};
}

}  // namespace ranav
