#include "risk/dynamic_risk.hpp"

#include <cmath>

namespace ranav {

DynamicRisk::DynamicRisk(double k, const Vec2& mu, const Vec2& v, double k1, double r_min)
    : k_(k), mu_(mu), v_(v), k1_(k1), r_min_(r_min) {}

double DynamicRisk::value(const Vec2& p) const {
  Vec2 g;
  return value_and_gradient(p, &g);
}

double DynamicRisk::value_and_gradient(const Vec2& p, Vec2* grad) const {
  // Eq. 6.
  const Vec2 r = p - mu_;
  const double n = r.norm();
  const double vr = v_.dot(r);
  if (n < r_min_) {
    // Clamped core: R = k / r_min^2 exp(k1 v.r / r_min), grad = R k1 v / r_min.
    const double val = k_ / (r_min_ * r_min_) * std::exp(k1_ * vr / r_min_);
    *grad = val * k1_ / r_min_ * v_;
    return val;
  }
  // Eq. 4.
  const double val = k_ / (n * n) * std::exp(k1_ * vr / n);
  // Eq. 5 corrected (errata item 5):
  // grad R = R [ -2 r/|r|^2 + k1 (v/|r| - (v.r) r/|r|^3) ].
  const double n2 = n * n;
  const Vec2 bracket = (-2.0 / n2) * r + k1_ * (v_ / n - (vr / (n2 * n)) * r);
  *grad = val * bracket;
  return val;
}

double DynamicRisk::support_radius(double eps) const {
  // Outside the core R <= k / |r|^2 exp(k1 |v|); inside it R <= k / r_min^2 exp(k1 |v|).
  const double bound = k_ * std::exp(k1_ * v_.norm());
  if (!(bound / (r_min_ * r_min_) >= eps) || k_ <= 0.0) return -1.0;
  return std::sqrt(bound / eps);
}

}  // namespace ranav
