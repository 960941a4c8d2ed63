// The risk of one static (Type I or Type III) obstacle: a 2-D Gaussian,
// Section IV-A, eq. 1-3 in their corrected forms (paper-errata items 1-3).
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>

#include "common/geometry.hpp"
#include "risk/risk_params.hpp"

namespace ranav {

/// Eq. 3, corrected (errata item 2): Sigma = Rot(yaw) diag(sx^2, sy^2) Rot(yaw)^T
/// with s = max(sigma_factor x half_extent, sigma_min) along the obstacle's own axes.
Eigen::Matrix2d static_covariance(const Vec2& half_extent, double yaw, double sigma_factor,
                                  double sigma_min);

/// One Gaussian risk source with its inverse covariance precomputed.
class StaticRisk {
 public:
  StaticRisk() = default;
  /// Weight k, centre mu, covariance sigma (symmetric positive definite).
  StaticRisk(double k, const Vec2& mu, const Eigen::Matrix2d& sigma, RiskNormalisation norm);

  /// R(p), eq. 1.
  double value(const Vec2& p) const;
  /// R(p) and, in `grad`, its gradient (eq. 2).
  double value_and_gradient(const Vec2& p, Vec2* grad) const;
  /// The value at the centre (k in peak form, k / (2 pi sqrt(det S)) in density form).
  double amplitude() const { return amplitude_; }
  /// Half sizes of the axis-aligned box outside which R < eps (zero box when the peak is < eps).
  Vec2 support_half_extent(double eps) const;
  const Vec2& center() const { return mu_; }

 private:
  double amplitude_ = 0.0;
  Vec2 mu_ = Vec2::Zero();
  Eigen::Matrix2d sigma_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d sigma_inv_ = Eigen::Matrix2d::Identity();
};

}  // namespace ranav
