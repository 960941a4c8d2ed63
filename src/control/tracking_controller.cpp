#include "control/tracking_controller.hpp"

#include "control/point_mass.hpp"

namespace ranav {

void TrackingControllerParams::describe(ParamTable& t) {
  t.add("kp", kp, "position gain of the tracking controller (1/s^2)", 0, 1e4);
  t.add("kd", kd, "velocity gain of the tracking controller (1/s)", 0, 1e3);
}

Vec2 TrackingController::acceleration(const Vec2& p, const Vec2& v, const TrajectoryPoint& ref,
                                      double a_max) const {
  const Vec2 a = ref.a + params_.kp * (ref.p - p) + params_.kd * (ref.v - v);
  return clamp_norm(a, a_max);
}

}  // namespace ranav
