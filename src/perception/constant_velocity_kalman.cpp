#include "perception/constant_velocity_kalman.hpp"

#include <Eigen/Dense>

namespace ranav {

void KalmanParams::describe(ParamTable& t) {
  t.add("kf_accel_sd", accel_sd, "Kalman process noise: white-noise acceleration per axis (m/s^2)", 1e-3, 100);
  t.add("kf_meas_sd", meas_sd, "Kalman measurement noise: cluster-centre standard deviation (m)", 1e-4, 10);
  t.add("kf_init_vel_sd", init_vel_sd, "prior velocity standard deviation of a new track (m/s)", 1e-3, 100);
}

void ConstantVelocityKalman::init(const Vec2& z, const KalmanParams& p) {
  x_ << z.x(), z.y(), 0.0, 0.0;
  P_.setZero();
  P_(0, 0) = P_(1, 1) = p.meas_sd * p.meas_sd;
  P_(2, 2) = P_(3, 3) = p.init_vel_sd * p.init_vel_sd;
}

void ConstantVelocityKalman::predict(double dt, const KalmanParams& p) {
  if (dt <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = p.accel_sd * p.accel_sd;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    Q(a, a) = q * dt * dt * dt / 3.0;
    Q(a, a + 2) = Q(a + 2, a) = q * dt * dt / 2.0;
    Q(a + 2, a + 2) = q * dt;
  }
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

void ConstantVelocityKalman::update(const Vec2& z, const KalmanParams& p) {
  // H = [I 0]: the innovation covariance is the position block plus R.
  const Eigen::Matrix2d S =
      P_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * (p.meas_sd * p.meas_sd);
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
  const Vec2 innovation = z - x_.head<2>();
  x_ += K * innovation;
  // Joseph form keeps P symmetric positive definite.
  Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * (p.meas_sd * p.meas_sd);
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
}

}  // namespace ranav
