// Control-point initialisation along the risk gradient (paper eq. 13,
// errata 16) and the fixed active set of the dynamic risk term (errata 14).
// The risk field is any callable, so this file does not depend on src/risk.
#pragma once
#include <functional>
#include <vector>

#include "common/geometry.hpp"
#include "common/params.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// A risk field: returns R(p) and, when `grad` is non-null, writes dR/dp.
using RiskFn = std::function<double(const Vec2& p, Vec2* grad)>;

/// Parameters of eq. 13 (the paper gives no values).
struct RiskInitialisationParams {
  double r_d = 0.3;           // shift distance [m]
  double R_thresh = 0.5;      // risk at or above which a control point is shifted
  double min_gradient = 1e-9; // |grad R| below this gives no direction: no shift
  void describe(ParamTable& t) {
    t.add("r_d", r_d, "control-point shift along -grad R (eq. 13) [m]", 0, 100);
    t.add("R_thresh", R_thresh, "risk at which control points are shifted / Jr is active", 0, 1e9);
    t.add("min_gradient", min_gradient, "smallest |grad R| that defines a shift direction", 0, 1e9);
  }
};

/// eq. 13: Q_i <- Q_i - r_d grad R / |grad R| for every free control point
/// (not the first and last three) with R(Q_i) >= R_thresh and
/// |grad R| >= min_gradient. One pass, each point shifted at most once.
/// Returns how many points moved.
int shift_along_risk_gradient(ControlPoints& q, const RiskFn& risk,
                              const RiskInitialisationParams& params);

/// The active set of Jr fixed before a solve: entry i is 1 when
/// R(Q_i) >= R_thresh at the given control points.
std::vector<char> risk_active_set(const ControlPoints& q, const RiskFn& risk, double R_thresh);

}  // namespace ranav
