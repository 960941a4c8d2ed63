#include "world/behaviour.hpp"

#include <algorithm>

namespace ranav {

BehaviourDriver::BehaviourDriver(const Obstacle& obstacle)
    : kind_(obstacle.behaviour.kind),
      motion_(obstacle.behaviour.motion),
      triggers_(obstacle.behaviour.triggers),
      p_(obstacle.shape.center) {
  if (kind_ == Behaviour::Kind::Dynamic) {
    started_ = true;
    start_time_ = 0.0;
  }
  if (kind_ == Behaviour::Kind::Stationary) finished_ = true;
}

void BehaviourDriver::check_triggers(double t, const Vec2& robot_p, const SightTest& robot_visible) {
  if (kind_ != Behaviour::Kind::SuddenStart || started_) return;
  const double dist = (robot_p - p_).norm();
  for (const Trigger& trig : triggers_) {
    bool fired = false;
    switch (trig.kind) {
      case Trigger::Kind::Distance: fired = dist <= trig.distance; break;
      case Trigger::Kind::Time: fired = t >= trig.time; break;
      case Trigger::Kind::LineOfSight: fired = dist <= trig.max_range && robot_visible(); break;
    }
    if (fired) {
      started_ = true;
      start_time_ = t;
      return;
    }
  }
}

void BehaviourDriver::advance(double t, double dt) {
  const Vec2 before = p_;
  if (started_ && !finished_) {
    const double begin = std::max(t, walk_start_time());
    const double duration = t + dt - begin;
    if (duration > 0.0) walk(motion_.speed * duration);
  }
  v_ = (p_ - before) / dt;
}

void BehaviourDriver::walk(double distance) {
  if (motion_.waypoints.empty()) {
    p_ += distance * unit(motion_.heading);
    return;
  }
  const size_t n = motion_.waypoints.size();
  // A loop of coincident waypoints would never consume the distance: stop
  // after visiting every waypoint once without moving.
  size_t idle_visits = 0;
  while (distance > 0.0 && !finished_ && idle_visits <= n) {
    const Vec2 target = motion_.waypoints[next_waypoint_];
    const double remaining = (target - p_).norm();
    if (remaining > distance) {
      p_ += (target - p_) * (distance / remaining);
      return;
    }
    p_ = target;
    distance -= remaining;
    idle_visits = remaining > 0.0 ? 0 : idle_visits + 1;
    if (next_waypoint_ + 1 < n)
      ++next_waypoint_;
    else if (motion_.end == Motion::End::Loop)
      next_waypoint_ = 0;
    else
      finished_ = true;
  }
}

}  // namespace ranav
