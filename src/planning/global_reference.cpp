#include "planning/global_reference.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ranav {

namespace {

/// The quintic's coefficients (in tau = t / T, scaled to t) from its end states.
Eigen::Matrix<double, 6, 1> quintic(double T, const Eigen::Matrix<double, 6, 1>& d) {
  // d = (s0, v0, a0, s1, v1, a1); in tau the derivatives scale by T^k.
  const double s0 = d(0), v0 = d(1) * T, a0 = d(2) * T * T;
  const double s1 = d(3), v1 = d(4) * T, a1 = d(5) * T * T;
  Eigen::Matrix<double, 6, 1> c;
  c(0) = s0;
  c(1) = v0;
  c(2) = 0.5 * a0;
  c(3) = -10 * s0 - 6 * v0 - 1.5 * a0 + 10 * s1 - 4 * v1 + 0.5 * a1;
  c(4) = 15 * s0 + 8 * v0 + 1.5 * a0 - 15 * s1 + 7 * v1 - a1;
  c(5) = -6 * s0 - 3 * v0 - 0.5 * a0 + 6 * s1 - 3 * v1 + 0.5 * a1;
  return c;
}

/// The 6 x 6 matrix H with snap cost = d^T H d for a piece of duration T.
Eigen::Matrix<double, 6, 6> snap_hessian(double T) {
  Eigen::Matrix<double, 6, 6> H;
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
    e(j) = 1.0;
    const Eigen::Matrix<double, 6, 1> c = quintic(T, e);
    // Snap in tau: 24 c4 + 120 c5 tau; integral over [0, 1] of its square, over T^7.
    H.col(j) << c(4), c(5), 0, 0, 0, 0;
  }
  Eigen::Matrix<double, 6, 6> out;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double p4 = H(0, i), p5 = H(1, i), q4 = H(0, j), q5 = H(1, j);
      // integral (24 p4 + 120 p5 tau)(24 q4 + 120 q5 tau) dtau
      out(i, j) = (576 * p4 * q4 + 1440 * (p4 * q5 + p5 * q4) + 4800 * p5 * q5) / std::pow(T, 7);
    }
  return out;
}

}  // namespace

double quintic_snap_cost(double T, double s0, double v0, double a0, double s1, double v1,
                         double a1) {
  Eigen::Matrix<double, 6, 1> d;
  d << s0, v0, a0, s1, v1, a1;
  return d.dot(snap_hessian(T) * d);
}

void min_snap_via(double T1, double T2, double s0, double v0, double a0, double s1, double s2,
                  double v2, double a2, double& v1, double& a1) {
  // The cost d1' H1 d1 + d2' H2 d2 is quadratic in x = (v1, a1), which sit
  // at rows 4-5 of the first piece's states and 1-2 of the second's.
  const Eigen::Matrix<double, 6, 6> H1 = snap_hessian(T1), H2 = snap_hessian(T2);
  Eigen::Matrix<double, 6, 1> d1, d2;
  d1 << s0, v0, a0, s1, 0.0, 0.0;
  d2 << s1, 0.0, 0.0, s2, v2, a2;
  const Eigen::Matrix2d A = H1.block<2, 2>(4, 4) + H2.block<2, 2>(1, 1);
  const Eigen::Vector2d b = H1.block<2, 6>(4, 0) * d1 + H2.block<2, 6>(1, 0) * d2;
  const Eigen::Vector2d x = A.ldlt().solve(-b);
  v1 = x(0);
  a1 = x(1);
}

GlobalReference::GlobalReference(const Vec2& start, const Vec2& goal, double v_max, double v0,
                                 double a0) {
  const double L = (goal - start).norm();
  if (L > 1e-9) dir_ = (goal - start) / L;
  const int pieces = L > 4.0 ? static_cast<int>(std::floor(L / 4.0)) + 1 : 1;
  std::vector<double> T(pieces, L / pieces / std::max(v_max, 1e-9));
  T.front() *= 2.0;
  T.back() *= 2.0;  // the same piece when there is one: four times, as released
  t_.assign(1, 0.0);
  for (double d : T) t_.push_back(t_.back() + d);
  s_.resize(pieces + 1);
  for (int k = 0; k <= pieces; ++k) s_[k] = L * k / pieces;
  v_.assign(pieces + 1, 0.0);
  a_.assign(pieces + 1, 0.0);
  v_[0] = v0;
  a_[0] = a0;
  if (pieces == 1) return;
  // Minimum snap: the interior speeds and accelerations minimise the sum of
  // the pieces' costs, a quadratic d^T H d in all waypoint derivatives.
  const int n = 3 * (pieces + 1), free = 2 * (pieces - 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < pieces; ++k) H.block<6, 6>(3 * k, 3 * k) += snap_hessian(T[k]);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  std::vector<int> free_idx, fixed_idx;
  for (int k = 0; k <= pieces; ++k) {
    d(3 * k) = s_[k];
    for (int r = 1; r <= 2; ++r) {
      const bool interior = k > 0 && k < pieces;
      (interior ? free_idx : fixed_idx).push_back(3 * k + r);
    }
    fixed_idx.push_back(3 * k);
  }
  d(1) = v0;
  d(2) = a0;
  Eigen::MatrixXd Hff(free, free), Hfx(free, static_cast<int>(fixed_idx.size()));
  Eigen::VectorXd dx(fixed_idx.size());
  for (size_t j = 0; j < fixed_idx.size(); ++j) dx(j) = d(fixed_idx[j]);
  for (int i = 0; i < free; ++i) {
    for (int j = 0; j < free; ++j) Hff(i, j) = H(free_idx[i], free_idx[j]);
    for (size_t j = 0; j < fixed_idx.size(); ++j) Hfx(i, j) = H(free_idx[i], fixed_idx[j]);
  }
  const Eigen::VectorXd df = Hff.ldlt().solve(-Hfx * dx);
  for (int i = 0; i < free; ++i) {
    const int k = free_idx[i] / 3, r = free_idx[i] % 3;
    (r == 1 ? v_ : a_)[k] = df(i);
  }
}

double GlobalReference::eval(double t, int derivative) const {
  if (t_.size() < 2) return 0.0;
  t = std::clamp(t, 0.0, duration());
  const int pieces = static_cast<int>(t_.size()) - 1;
  int k = static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  k = std::clamp(k, 0, pieces - 1);
  const double T = t_[k + 1] - t_[k], tau = (t - t_[k]) / T;
  Eigen::Matrix<double, 6, 1> d;
  d << s_[k], v_[k], a_[k], s_[k + 1], v_[k + 1], a_[k + 1];
  const Eigen::Matrix<double, 6, 1> c = quintic(T, d);
  double value = 0.0;
  for (int i = 5; i >= derivative; --i) {
    double f = 1.0;
    for (int j = 0; j < derivative; ++j) f *= i - j;
    value = value * tau + f * c(i);
  }
  return value / std::pow(T, derivative);
}

Vec2 GlobalReference::velocity_at_distance(double s, double t_step) const {
  double t = 0.0;
  while (t < duration() && distance(t) < s) t += t_step;
  return dir_ * speed(t);
}

double GlobalReference::snap_cost() const {
  double c = 0.0;
  for (size_t k = 0; k + 1 < t_.size(); ++k)
    c += quintic_snap_cost(t_[k + 1] - t_[k], s_[k], v_[k], a_[k], s_[k + 1], v_[k + 1], a_[k + 1]);
  return c;
}

}  // namespace ranav
