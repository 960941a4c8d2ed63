// The cost terms of the back-end trajectory optimisation (paper Section V-B,
// eq. 14-20, corrected as in shared/notes/paper-errata.md items 13-15, 17;
// EGO-Planner's terms for the baseline). Each term is one function that
// returns its value and ADDS its analytic gradient with respect to every
// control point to `grad` (2 x N, same shape as `q`).
#pragma once
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Which smoothness cost (eq. 15, errata 17).
enum class SmoothnessForm {
  Ego,   // sum |Q_{i+3} - 3Q_{i+2} + 3Q_{i+1} - Q_i|^2: jerk differences, no ts
  Paper  // sum |A_i|^2 + sum |J_i|^2 with the eq. 12 control points (ts scaled)
};

/// Which feasibility cost (eq. 17-18).
enum class FeasibilityForm {
  Ego,   // per axis: (|V_x| - v_max)^2 / ts^2 and (|A_x| - a_max)^2 beyond the limits
  Paper  // g(|V|^2 - v_max^2) + g(|A|^2 - a_max^2), g(x) = max(0, x)^3
};

/// Parses "ego" / "paper" (throws std::invalid_argument otherwise).
SmoothnessForm parse_smoothness_form(const std::string& s);
FeasibilityForm parse_feasibility_form(const std::string& s);

/// One {p, v} anchor pair of EGO-Planner: a point p on an obstacle's surface
/// and the unit direction v pointing from the obstacle towards free space.
struct AnchorPair {
  Vec2 p = Vec2::Zero();
  Vec2 v = Vec2::UnitX();
};

/// Anchor pairs per control point: entry i holds the pairs of Q_i (may be
/// empty). Size N, or empty for no collision term.
using AnchorPairs = std::vector<std::vector<AnchorPair>>;

/// A perceived moving object with a constant-velocity prediction.
struct PredictedObject {
  Vec2 position = Vec2::Zero();  // where it was observed [m]
  Vec2 velocity = Vec2::Zero();  // estimated velocity [m/s]
  double observed_at = 0.0;      // absolute time of the observation [s]
  double radius = 0.0;           // its radius [m]
};

/// The moving objects that Jr keeps the trajectory away from, and the active
/// set of control points fixed before the solve (errata 14): active[i] != 0
/// when Q_i is penalised; empty means every control point is active.
struct PredictedObjects {
  std::vector<PredictedObject> objects;
  std::vector<char> active;
};

/// The reference of the fitness term: the positions at the knots of the
/// spline to stay near (UniformBspline::knot_points(), N - 2 points).
struct FitReference {
  std::vector<Vec2> points;
};

/// Smoothness Js (eq. 15 or EGO's jerk-only form, errata 17).
double smoothness_cost(const ControlPoints& q, double ts, SmoothnessForm form,
                       ControlPoints& grad);

/// Static collision Jc (eq. 16 corrected, errata 13). For each pair {p, v} of
/// Q_i: d = (Q_i - p).v, e = dist0 - d; cost 0 for e <= 0, e^3 for
/// 0 < e <= dist0, 3 dist0 e^2 - 3 dist0^2 e + dist0^3 beyond (C2).
double collision_cost(const ControlPoints& q, const AnchorPairs& anchors, double dist0,
                      ControlPoints& grad);

/// Feasibility Jd (eq. 17-18, or EGO's per-axis form) over all velocity and
/// acceleration control points.
double feasibility_cost(const ControlPoints& q, double ts, double v_max, double a_max,
                        FeasibilityForm form, ControlPoints& grad);

/// Fitness Jfit of EGO's refinement: for each interior knot k (1..N-4), the
/// error x between the knot's position (Q_k + 4Q_{k+1} + Q_{k+2})/6 and the
/// reference, split along the reference tangent t (from its neighbours) and
/// across it: (x.t)^2 / along_scale2 + (x cross t)^2 / cross_scale2.
double fitness_cost(const ControlPoints& q, const FitReference& ref, double along_scale2,
                    double cross_scale2, ControlPoints& grad);

/// Time at which the spline is nearest in influence to control point i: the
/// peak of its basis function, t_i = start_time + (i - 1) ts (errata 15).
inline double control_point_time(int i, double start_time, double ts) {
  return start_time + (i - 1) * ts;
}

/// Dynamic risk Jr (eq. 19-20 corrected, errata 14-15). For each active Q_i
/// and object j: P_j = p_j + v_j (t_i - t_obs,j) with t_i from
/// control_point_time(); d = |Q_i - P_j| - radius_j; cost g(C - d),
/// g(x) = max(0, x)^3.
double risk_cost(const ControlPoints& q, const PredictedObjects& objects, double start_time,
                 double ts, double clearance, ControlPoints& grad);

}  // namespace ranav
