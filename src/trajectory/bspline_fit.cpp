#include "trajectory/bspline_fit.hpp"

#include <Eigen/QR>
#include <stdexcept>

namespace ranav {

UniformBspline fit_uniform_bspline(const std::vector<Vec2>& points, const Vec2& start_vel,
                                   const Vec2& end_vel, const Vec2& start_acc,
                                   const Vec2& end_acc, double ts, double start_time) {
  const int k = static_cast<int>(points.size());
  if (k < 2) throw std::invalid_argument("fit_uniform_bspline: needs at least 2 points");
  if (!(ts > 0.0)) throw std::invalid_argument("fit_uniform_bspline: ts must be positive");
  const int n = k + 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k + 4, n);
  Eigen::MatrixXd b(k + 4, 2);
  for (int i = 0; i < k; ++i) {
    a(i, i) = 1.0 / 6.0;
    a(i, i + 1) = 4.0 / 6.0;
    a(i, i + 2) = 1.0 / 6.0;
    b.row(i) = points[i].transpose();
  }
  const double v = 1.0 / (2.0 * ts), acc = 1.0 / (ts * ts);
  a(k, 0) = -v;
  a(k, 2) = v;
  b.row(k) = start_vel.transpose();
  a(k + 1, n - 3) = -v;
  a(k + 1, n - 1) = v;
  b.row(k + 1) = end_vel.transpose();
  a(k + 2, 0) = acc;
  a(k + 2, 1) = -2.0 * acc;
  a(k + 2, 2) = acc;
  b.row(k + 2) = start_acc.transpose();
  a(k + 3, n - 3) = acc;
  a(k + 3, n - 2) = -2.0 * acc;
  a(k + 3, n - 1) = acc;
  b.row(k + 3) = end_acc.transpose();
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
  return UniformBspline(x.transpose(), ts, start_time);
}

}  // namespace ranav
