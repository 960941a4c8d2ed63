#include "control/point_mass.hpp"

namespace ranav {

Vec2 clamp_norm(const Vec2& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm && n > 0.0 ? Vec2(v * (max_norm / n)) : v;
}

Vec2 PointMass::next_velocity(const Vec2& v, const Vec2& a, double dt, double a_max, double v_max) {
  return clamp_norm(v + clamp_norm(a, a_max) * dt, v_max);
}

}  // namespace ranav
