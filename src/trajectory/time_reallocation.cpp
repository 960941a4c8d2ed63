#include "trajectory/time_reallocation.hpp"

#include <algorithm>
#include <cmath>

#include "trajectory/bspline_fit.hpp"

namespace ranav {

Vec2 NonUniformBspline::position(double t) const {
  constexpr int p = kBsplineDegree;
  const int m = static_cast<int>(knots.size()) - 1;
  t = std::clamp(t, start_time(), end_time());
  // The span [u_k, u_k+1) holding t, k in [p, m - p - 1].
  const auto it = std::upper_bound(knots.begin() + p, knots.begin() + (m - p), t);
  const int k = std::clamp(static_cast<int>(it - knots.begin()) - 1, p, m - p - 1);
  Vec2 d[p + 1];
  for (int j = 0; j <= p; ++j) d[j] = q.col(j + k - p);
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double lo = knots[j + k - p], hi = knots[j + 1 + k - r];
      const double alpha = hi > lo ? (t - lo) / (hi - lo) : 0.0;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  return d[p];
}

NonUniformBspline lengthen_time(const UniformBspline& spline, double ratio) {
  NonUniformBspline out;
  out.q = spline.control_points();
  const int n = spline.num_control_points();
  const int m = n + kBsplineDegree;  // the last knot's index
  out.knots.resize(m + 1);
  for (int i = 0; i <= m; ++i)
    out.knots[i] = spline.start_time() + (i - kBsplineDegree) * spline.ts();
  const int num1 = 5, num2 = m - 5;
  if (num2 <= num1) return out;
  const double delta = (ratio - 1.0) * (out.knots[num2] - out.knots[num1]);
  const double inc = delta / (num2 - num1);
  for (int i = num1 + 1; i <= num2; ++i) out.knots[i] += (i - num1) * inc;
  for (int i = num2 + 1; i <= m; ++i) out.knots[i] += delta;
  return out;
}

double hull_feasibility_ratio(const UniformBspline& spline, const TimeReallocationParams& params) {
  // The largest per-axis magnitude of the hull points above `limit`; EGO
  // starts it at -1, so a limit nobody exceeds contributes
  // max(-1 / v_max, sqrt(1 / a_max)) to the ratio, as released.
  const auto worst_above = [](const ControlPoints& hull, double limit) {
    double worst = -1.0;
    for (int i = 0; i < hull.cols(); ++i) {
      const double m = hull.col(i).cwiseAbs().maxCoeff();
      if (m > limit) worst = std::max(worst, m);
    }
    return worst;
  };
  const double v_worst = worst_above(spline.velocity_control_points(),
                                     params.v_max * (1.0 + params.tolerance) + 1e-4);
  const double a_worst = worst_above(spline.acceleration_control_points(),
                                     params.a_max * (1.0 + params.tolerance) + 1e-4);
  if (v_worst < 0.0 && a_worst < 0.0) return 1.0;
  return std::max(v_worst / params.v_max, std::sqrt(std::abs(a_worst) / params.a_max));
}

namespace {

/// Whether and by how much to stretch: EGO's per-axis hull test, or the
/// peak |v| and |a| against the robot's (Euclidean) limits.
TimeReallocation stretch_needed(const UniformBspline& spline, const TimeReallocationParams& params) {
  TimeReallocation out;
  if (params.check == "hull_per_axis") {
    out.v_peak = spline.max_velocity_hull();
    out.a_peak = spline.max_acceleration_hull();
    const double ratio = hull_feasibility_ratio(spline, params);
    out.stretched = ratio > 1.0;
    if (out.stretched) out.ratio = ratio;
    return out;
  }
  out.v_peak = spline.max_velocity();
  out.a_peak = spline.max_acceleration();
  const bool too_fast = out.v_peak > params.v_max * (1.0 + params.tolerance);
  const bool too_hard = out.a_peak > params.a_max * (1.0 + params.tolerance);
  if (!too_fast && !too_hard) return out;
  out.ratio = std::max({1.0, out.v_peak / params.v_max, std::sqrt(out.a_peak / params.a_max)});
  out.stretched = true;
  return out;
}

}  // namespace

TimeReallocation reallocate_time(UniformBspline& spline, const TimeReallocationParams& params,
                                 const BoundaryDerivatives* boundary) {
  const TimeReallocation out = stretch_needed(spline, params);
  if (!out.stretched) return out;
  // The positions to refit at a uniform interval dt, and the end derivatives
  // of the stretched curve (used when no boundary is given).
  std::vector<Vec2> points;
  double dt = 0.0;
  BoundaryDerivatives own;
  if (params.stretch == "lengthen_interior") {
    const NonUniformBspline longer = lengthen_time(spline, out.ratio);
    const int segments = spline.num_segments();
    dt = (longer.end_time() - longer.start_time()) / segments;
    for (int k = 0; k <= segments; ++k)
      points.push_back(longer.position(longer.start_time() + k * dt));
    // lengthenTime keeps the first and last knot intervals: the end derivatives stay.
    own.start_vel = spline.velocity(spline.start_time());
    own.end_vel = spline.velocity(spline.end_time());
    own.start_acc = spline.acceleration(spline.start_time());
    own.end_acc = spline.acceleration(spline.end_time());
  } else {
    const UniformBspline stretched = spline.time_scaled(out.ratio);
    points = stretched.knot_points();
    dt = stretched.ts();
    own.start_vel = stretched.velocity(stretched.start_time());
    own.end_vel = stretched.velocity(stretched.end_time());
    own.start_acc = stretched.acceleration(stretched.start_time());
    own.end_acc = stretched.acceleration(stretched.end_time());
  }
  const BoundaryDerivatives bd = boundary ? *boundary : own;
  spline = fit_uniform_bspline(points, bd.start_vel, bd.end_vel, bd.start_acc, bd.end_acc, dt,
                               spline.start_time());
  return out;
}

}  // namespace ranav
