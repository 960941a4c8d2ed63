// Time reallocation of EGO-Planner's refinement step: when the spline exceeds
// its velocity or acceleration limit, every knot interval is stretched and
// the spline is resampled.
#pragma once
#include "common/params.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Limits and tolerance of the reallocation (EGO's released values).
struct TimeReallocationParams {
  double v_max = 2.0;              // m/s
  double a_max = 3.0;              // m/s^2
  double tolerance = 0.05;         // stretch only beyond (1 + tolerance) x limit
  int samples_per_segment = 16;    // speed samples per segment before refining
  void describe(ParamTable& t) {
    t.add("v_max", v_max, "velocity limit [m/s]", 1e-6, 1e3);
    t.add("a_max", a_max, "acceleration limit [m/s^2]", 1e-6, 1e4);
    t.add("tolerance", tolerance, "relative excess over a limit that triggers reallocation", 0, 10);
    t.add("samples_per_segment", samples_per_segment,
          "speed samples per segment for the peak-speed search", 1, 1000);
  }
};

/// Boundary derivatives imposed on the resampled spline.
struct BoundaryDerivatives {
  Vec2 start_vel = Vec2::Zero();
  Vec2 end_vel = Vec2::Zero();
  Vec2 start_acc = Vec2::Zero();
  Vec2 end_acc = Vec2::Zero();
};

/// What a reallocation did.
struct TimeReallocation {
  bool stretched = false;
  double ratio = 1.0;   // new ts / old ts
  double v_peak = 0.0;  // peak |v| before
  double a_peak = 0.0;  // peak |a| before
};

/// If the peak speed or acceleration exceeds its limit by more than the
/// tolerance, multiplies ts by ratio = max(v/v_max, sqrt(a/a_max)) (EGO's rule)
/// and refits the spline, with the same number of segments and start time, to
/// the stretched spline sampled at its knots. The refit's end derivatives are
/// `boundary` when given, else the stretched spline's own (then the refit is
/// the stretched spline exactly and lands on the limits). With other boundary
/// values the result may exceed again: the caller repeats.
TimeReallocation reallocate_time(UniformBspline& spline, const TimeReallocationParams& params,
                                 const BoundaryDerivatives* boundary = nullptr);

}  // namespace ranav
