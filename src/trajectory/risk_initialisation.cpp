#include "trajectory/risk_initialisation.hpp"

namespace ranav {

int shift_along_risk_gradient(ControlPoints& q, const RiskFn& risk,
                              const RiskInitialisationParams& params) {
  int moved = 0;
  const int n = static_cast<int>(q.cols());
  for (int i = kBsplineDegree; i < n - kBsplineDegree; ++i) {
    Vec2 g = Vec2::Zero();
    const double r = risk(q.col(i), &g);
    if (r < params.R_thresh) continue;
    const double norm = g.norm();
    // At a risk peak or on a plateau there is no descent direction (errata 16).
    if (!(norm >= params.min_gradient)) continue;
    // eq. 13
    q.col(i) -= params.r_d * g / norm;
    ++moved;
  }
  return moved;
}

std::vector<char> risk_active_set(const ControlPoints& q, const RiskFn& risk, double R_thresh) {
  std::vector<char> active(q.cols(), 0);
  for (Eigen::Index i = 0; i < q.cols(); ++i)
    active[i] = risk(q.col(i), nullptr) >= R_thresh ? 1 : 0;
  return active;
}

}  // namespace ranav
