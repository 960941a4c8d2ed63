// Time reallocation of EGO-Planner's refinement step: when the spline exceeds
// its velocity or acceleration limit, the knot intervals are stretched and
// the spline is resampled. How the need is measured (`check`): EGO's
// checkFeasibility on the per-axis control hull, or the peak |v| and |a| on
// the curve ('sampled_norm', a name kept from when the peak speed was
// searched by sampling; both peaks are exact now). How time is stretched (`stretch`): EGO's lengthenTime,
// which keeps the first knots and stretches the interior, or every interval
// alike.
#pragma once
#include <string>
#include <vector>

#include "common/params.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Limits and tolerance of the reallocation (EGO's released values).
struct TimeReallocationParams {
  double v_max = 2.0;              // m/s
  double a_max = 3.0;              // m/s^2
  double tolerance = 0.05;         // stretch only beyond (1 + tolerance) x limit
  std::string check = "sampled_norm";  // "sampled_norm" or "hull_per_axis" (EGO's checkFeasibility)
  std::string stretch = "uniform";     // "uniform" or "lengthen_interior" (EGO's lengthenTime)
  void describe(ParamTable& t) {
    t.add("v_max", v_max, "velocity limit [m/s]", 1e-6, 1e3);
    t.add("a_max", a_max, "acceleration limit [m/s^2]", 1e-6, 1e4);
    t.add("tolerance", tolerance, "relative excess over a limit that triggers reallocation", 0, 10);
    t.add("check", check, "the need to stretch: the peak |v| and |a|, or EGO's per-axis hull",
          {"sampled_norm", "hull_per_axis"});
    t.add("stretch", stretch, "every interval alike, or EGO's lengthenTime (interior only)",
          {"uniform", "lengthen_interior"});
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

/// If the spline exceeds a limit by more than the tolerance (`check`),
/// stretches time by ratio = max(v/v_max, sqrt(a/a_max)) (EGO's rule,
/// `stretch`) and refits the spline, with the same number of segments and
/// start time, to the stretched curve sampled at a uniform interval. The
/// refit's end derivatives are `boundary` when given, else the stretched
/// curve's own (then a uniform stretch is refitted exactly and lands on the
/// limits). With other boundary values the result may exceed again: the
/// caller repeats.
TimeReallocation reallocate_time(UniformBspline& spline, const TimeReallocationParams& params,
                                 const BoundaryDerivatives* boundary = nullptr);

/// A cubic B-spline on a general knot vector (EGO's knots u_i, of which
/// u_3 .. u_{N} span the curve): EGO's lengthened spline.
struct NonUniformBspline {
  ControlPoints q;
  std::vector<double> knots;  // N + 4 values, non-decreasing
  double start_time() const { return knots[kBsplineDegree]; }
  double end_time() const { return knots[knots.size() - 1 - kBsplineDegree]; }
  /// de Boor's evaluation at t, clamped to the curve's time range.
  Vec2 position(double t) const;
};

/// EGO's lengthenTime: knots 0..5 stay, knots 6..N-2 move by (i - 5) x the
/// stretch of the interior, the rest by all of it, so that the interior
/// u_5 .. u_{N-2} lasts `ratio` times longer.
NonUniformBspline lengthen_time(const UniformBspline& spline, double ratio);

/// EGO's checkFeasibility: the ratio from the per-axis velocity and
/// acceleration control points exceeding limit x (1 + tolerance); 1 when none does.
double hull_feasibility_ratio(const UniformBspline& spline, const TimeReallocationParams& params);

}  // namespace ranav
