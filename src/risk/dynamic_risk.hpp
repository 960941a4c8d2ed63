// The risk of one moving (Type II) obstacle, Section IV-B, eq. 4-6:
// R_D = k / |r|^2 exp(k1 (v.r)/|r|), r = p - mu, larger in front of the
// obstacle (along v) than behind it.
#pragma once
#include "common/geometry.hpp"

namespace ranav {

/// One velocity-dependent risk source.
///
/// Singularity guard (errata item 4): |r| is replaced by rho = max(|r|, r_min)
/// in both places it appears, so inside the disc |r| < r_min the field is
/// k / r_min^2 exp(k1 (v.r)/r_min): finite, continuous at |r| = r_min, smooth
/// inside, with a kink (gradient jump) on the circle |r| = r_min.
class DynamicRisk {
 public:
  DynamicRisk() = default;
  /// Weight k (k_d x class x type), centre mu, velocity v, velocity weight k1, clamp r_min > 0.
  DynamicRisk(double k, const Vec2& mu, const Vec2& v, double k1, double r_min);

  /// R_D(p), eq. 4 with eq. 6.
  double value(const Vec2& p) const;
  /// R_D(p) and, in `grad`, its gradient (eq. 5 corrected, errata item 5).
  double value_and_gradient(const Vec2& p, Vec2* grad) const;
  /// Radius outside which R_D < eps; negative when R_D < eps everywhere.
  double support_radius(double eps) const;
  const Vec2& center() const { return mu_; }
  const Vec2& velocity() const { return v_; }

 private:
  double k_ = 0.0;
  Vec2 mu_ = Vec2::Zero();
  Vec2 v_ = Vec2::Zero();
  double k1_ = 0.0;
  double r_min_ = 1.0;
};

}  // namespace ranav
