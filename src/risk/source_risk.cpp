#include "risk/source_risk.hpp"

#include <algorithm>

namespace ranav {

SourceRisk::SourceRisk(const RiskSource& s, const RiskParams& params) {
  const double k = params.weight(s.cls, s.type) * s.weight;
  dynamic_ = s.type == ObstacleType::II_Moving;
  if (dynamic_) {
    // The clamp is at least the obstacle's own size: risk inside its body is
    // never looked at by a collision-free search, and this bounds the peak.
    const double r_min =
        std::max({params.r_min, std::abs(s.half_extent.x()), std::abs(s.half_extent.y())});
    dynamic_model_ = DynamicRisk(k, s.position, s.velocity, params.k1, r_min);
  } else {
    const Eigen::Matrix2d sigma =
        static_covariance(s.half_extent, s.yaw, params.sigma_factor, params.sigma_min);
    static_ = StaticRisk(k, s.position, sigma, params.normalisation_mode());
  }
}

double SourceRisk::value(const Vec2& p) const {
  return dynamic_ ? dynamic_model_.value(p) : static_.value(p);
}

double SourceRisk::value_and_gradient(const Vec2& p, Vec2* grad) const {
  return dynamic_ ? dynamic_model_.value_and_gradient(p, grad)
                  : static_.value_and_gradient(p, grad);
}

SupportBox SourceRisk::support(double eps) const {
  SupportBox b;
  if (dynamic_) {
    const double r = dynamic_model_.support_radius(eps);
    if (r < 0.0) return b;
    b.lo = dynamic_model_.center() - Vec2(r, r);
    b.hi = dynamic_model_.center() + Vec2(r, r);
  } else {
    if (!(static_.amplitude() >= eps) || static_.amplitude() <= 0.0) return b;
    const Vec2 h = static_.support_half_extent(eps);
    b.lo = static_.center() - h;
    b.hi = static_.center() + h;
  }
  b.empty = false;
  return b;
}

}  // namespace ranav
