#include "planning/emergency_stop.hpp"

#include <algorithm>
#include <memory>

#include "trajectory/uniform_bspline.hpp"

namespace ranav {

BrakingTrajectory::BrakingTrajectory(const Vec2& p, const Vec2& v, double t0, double a_max)
    : p0_(p), v0_(v), decel_(Vec2::Zero()), t0_(t0), duration_(0.0) {
  const double speed = v.norm();
  if (speed > 0.0 && a_max > 0.0) {
    decel_ = -v / speed * a_max;
    duration_ = speed / a_max;
  } else {
    v0_ = Vec2::Zero();
  }
}

TrajectoryPoint BrakingTrajectory::sample(double t) const {
  const double tau = std::clamp(t - t0_, 0.0, duration_);
  TrajectoryPoint out;
  out.p = p0_ + v0_ * tau + 0.5 * decel_ * tau * tau;
  if (t - t0_ < duration_) {
    out.v = v0_ + decel_ * tau;
    out.a = decel_;
  }
  return out;
}

Vec2 BrakingTrajectory::stop_position() const { return sample(end_time()).p; }

TrajectoryPtr make_braking_trajectory(const TrajectoryPoint& now, double t, double a_max) {
  return std::make_shared<BrakingTrajectory>(now.p, now.v, t, a_max);
}

TrajectoryPtr make_hold_trajectory(const Vec2& p, double t) {
  // EGO's six control points at odometry; the knot interval is immaterial
  // for a curve that does not move.
  ControlPoints q(2, 6);
  q.colwise() = p;
  return std::make_shared<UniformBspline>(q, 0.1, t);
}

}  // namespace ranav
