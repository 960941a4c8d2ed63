// Least-squares fit of a uniform cubic B-spline to sampled positions with end
// velocities and accelerations (the front end of EGO-Planner: its
// parameterizeToBspline, written from the published description).
#pragma once
#include <vector>

#include "common/geometry.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Fits a uniform cubic B-spline with knot interval `ts` whose knots
/// t0 + k ts pass (in the least-squares sense) through `points[k]`, with the
/// given velocity and acceleration at both ends. K points give K + 2 control
/// points. Rows: position [1 4 1]/6, velocity [-1 0 1]/(2 ts), acceleration
/// [1 -2 1]/ts^2. Needs K >= 2 and ts > 0 (throws std::invalid_argument).
UniformBspline fit_uniform_bspline(const std::vector<Vec2>& points, const Vec2& start_vel,
                                   const Vec2& end_vel, const Vec2& start_acc,
                                   const Vec2& end_acc, double ts, double start_time = 0.0);

}  // namespace ranav
