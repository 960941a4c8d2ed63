#include "risk/static_risk.hpp"

#include <algorithm>
#include <cmath>

namespace ranav {

Eigen::Matrix2d static_covariance(const Vec2& half_extent, double yaw, double sigma_factor,
                                  double sigma_min) {
  const double sx = std::max(sigma_factor * std::abs(half_extent.x()), sigma_min);
  const double sy = std::max(sigma_factor * std::abs(half_extent.y()), sigma_min);
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d rot;
  rot << c, -s, s, c;
  Eigen::Matrix2d d = Eigen::Matrix2d::Zero();
  d(0, 0) = sx * sx;
  d(1, 1) = sy * sy;
  Eigen::Matrix2d sigma = rot * d * rot.transpose();
  // Exactly symmetric, so that the quadratic form is the same whichever way it is summed.
  sigma(1, 0) = sigma(0, 1);
  return sigma;
}

StaticRisk::StaticRisk(double k, const Vec2& mu, const Eigen::Matrix2d& sigma,
                       RiskNormalisation norm)
    : mu_(mu), sigma_(sigma) {
  const double det = sigma(0, 0) * sigma(1, 1) - sigma(0, 1) * sigma(1, 0);
  sigma_inv_ << sigma(1, 1) / det, -sigma(0, 1) / det, -sigma(1, 0) / det, sigma(0, 0) / det;
  // Eq. 1 corrected (errata item 1): a 2-D density uses (2 pi)^2 under the root.
  amplitude_ = norm == RiskNormalisation::Peak ? k : k / (2.0 * kPi * std::sqrt(det));
}

double StaticRisk::value(const Vec2& p) const {
  const Vec2 d = p - mu_;
  const double q = d.dot(sigma_inv_ * d);
  // Eq. 1.
  return amplitude_ * std::exp(-0.5 * q);
}

double StaticRisk::value_and_gradient(const Vec2& p, Vec2* grad) const {
  const Vec2 d = p - mu_;
  const Vec2 sd = sigma_inv_ * d;
  // Eq. 1.
  const double r = amplitude_ * std::exp(-0.5 * d.dot(sd));
  // Eq. 2: grad R = -R Sigma^-1 (p - mu).
  *grad = -r * sd;
  return r;
}

Vec2 StaticRisk::support_half_extent(double eps) const {
  if (!(amplitude_ >= eps) || amplitude_ <= 0.0) return Vec2::Zero();
  // R >= eps  <=>  d^T S^-1 d <= c; that ellipse's bounding box has half sizes sqrt(c S_ii).
  const double c = 2.0 * std::log(amplitude_ / eps);
  return Vec2(std::sqrt(c * sigma_(0, 0)), std::sqrt(c * sigma_(1, 1)));
}

}  // namespace ranav
