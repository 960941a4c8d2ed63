// Feedback controller that makes the point-mass robot track a reference
// trajectory: a PD law on position and velocity error plus the reference
// acceleration as feed-forward.
#pragma once
#include "common/geometry.hpp"
#include "common/params.hpp"
#include "trajectory/trajectory.hpp"

namespace ranav {

/// Gains of the tracking controller. The defaults are critically damped
/// (kd = 2 sqrt(kp)): the error decays in about 1.5 s without overshoot.
struct TrackingControllerParams {
  double kp = 9.0;  // 1/s^2, position gain
  double kd = 6.0;  // 1/s, velocity gain
  void describe(ParamTable& t);
};

class TrackingController {
 public:
  explicit TrackingController(const TrackingControllerParams& params = {}) : params_(params) {}

  /// a = a_ref + kp (p_ref - p) + kd (v_ref - v), clamped to |a| <= a_max.
  Vec2 acceleration(const Vec2& p, const Vec2& v, const TrajectoryPoint& ref, double a_max) const;

  const TrackingControllerParams& params() const { return params_; }

 private:
  TrackingControllerParams params_;
};

}  // namespace ranav
