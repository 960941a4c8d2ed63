#include "baselines/straight/trapezoidal_line.hpp"

#include <algorithm>
#include <cmath>

namespace ranav {

TrapezoidalLine::TrapezoidalLine(const Vec2& from, const Vec2& to, double t0, double v_max, double a_max)
    : from_(from), length_((to - from).norm()), t0_(t0), accel_(a_max) {
  if (length_ > 0.0) dir_ = (to - from) / length_;
  if (length_ * a_max >= v_max * v_max) {
    peak_speed_ = v_max;
    t_accel_ = v_max / a_max;
    t_cruise_ = (length_ - v_max * v_max / a_max) / v_max;
  } else {
    peak_speed_ = std::sqrt(length_ * a_max);
    t_accel_ = peak_speed_ / a_max;
    t_cruise_ = 0.0;
  }
  duration_ = 2.0 * t_accel_ + t_cruise_;
}

double TrapezoidalLine::distance_at(double tau) const {
  tau = std::clamp(tau, 0.0, duration_);
  if (tau < t_accel_) return 0.5 * accel_ * tau * tau;
  const double accel_dist = 0.5 * accel_ * t_accel_ * t_accel_;
  if (tau < t_accel_ + t_cruise_) return accel_dist + peak_speed_ * (tau - t_accel_);
  const double left = duration_ - tau;
  return length_ - 0.5 * accel_ * left * left;
}

TrajectoryPoint TrapezoidalLine::sample(double t) const {
  const double tau = std::clamp(t - t0_, 0.0, duration_);
  TrajectoryPoint pt;
  pt.p = from_ + distance_at(tau) * dir_;
  // At rest outside [t0, t0 + duration); at t0 itself the profile already accelerates.
  if (t - t0_ < 0.0 || t - t0_ >= duration_) return pt;
  double speed = peak_speed_, acc = 0.0;
  if (tau < t_accel_) {
    speed = accel_ * tau;
    acc = accel_;
  } else if (tau >= t_accel_ + t_cruise_) {
    speed = accel_ * (duration_ - tau);
    acc = -accel_;
  }
  pt.v = speed * dir_;
  pt.a = acc * dir_;
  return pt;
}

}  // namespace ranav
