// The robot as a point mass in the plane with bounded speed and acceleration.
//
// Integrator: semi-implicit (symplectic) Euler at the fixed step dt,
//   v_{k+1} = clamp(v_k + a_k dt, v_max),  p_{k+1} = p_k + v_{k+1} dt.
// The trial loop computes v_{k+1} here and gives it to the robot's Box2D body,
// whose step performs exactly the position update; the position is read back.
#pragma once
#include "common/geometry.hpp"

namespace ranav {

/// `v` scaled down to norm `max_norm` when longer (direction kept).
Vec2 clamp_norm(const Vec2& v, double max_norm);

/// The point-mass model's velocity update over one step.
struct PointMass {
  /// v_{k+1} = clamp(v + clamp(a, a_max) dt, v_max).
  static Vec2 next_velocity(const Vec2& v, const Vec2& a, double dt, double a_max, double v_max);
  /// p_{k+1} = p + v_next dt (what the Box2D step does; for tests and prediction).
  static Vec2 next_position(const Vec2& p, const Vec2& v_next, double dt) { return p + v_next * dt; }
};

}  // namespace ranav
