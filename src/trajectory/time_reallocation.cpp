#include "trajectory/time_reallocation.hpp"

#include <algorithm>
#include <cmath>

#include "trajectory/bspline_fit.hpp"

namespace ranav {

TimeReallocation reallocate_time(UniformBspline& spline, const TimeReallocationParams& params,
                                 const BoundaryDerivatives* boundary) {
  TimeReallocation out;
  out.v_peak = spline.max_velocity(params.samples_per_segment);
  out.a_peak = spline.max_acceleration();
  const bool too_fast = out.v_peak > params.v_max * (1.0 + params.tolerance);
  const bool too_hard = out.a_peak > params.a_max * (1.0 + params.tolerance);
  if (!too_fast && !too_hard) return out;
  out.ratio = std::max({1.0, out.v_peak / params.v_max, std::sqrt(out.a_peak / params.a_max)});
  out.stretched = true;
  const UniformBspline stretched = spline.time_scaled(out.ratio);
  BoundaryDerivatives bd;
  if (boundary) {
    bd = *boundary;
  } else {
    bd.start_vel = stretched.velocity(stretched.start_time());
    bd.end_vel = stretched.velocity(stretched.end_time());
    bd.start_acc = stretched.acceleration(stretched.start_time());
    bd.end_acc = stretched.acceleration(stretched.end_time());
  }
  spline = fit_uniform_bspline(stretched.knot_points(), bd.start_vel, bd.end_vel, bd.start_acc,
                               bd.end_acc, stretched.ts(), stretched.start_time());
  return out;
}

}  // namespace ranav
