// A constant-velocity Kalman filter in the plane: state (px, py, vx, vy),
// position measurements. This is how perception estimates an object's
// velocity (the paper's v_obs of eq. 20, "estimated by point cloud
// registration across frames": here the registration is the association of
// cluster centres, and the filter turns their motion into a velocity).
//
// Process noise: white-noise acceleration with standard deviation
// `accel_sd` per axis (continuous spectral density q = accel_sd^2), so over a
// step dt each axis gets Q = q [dt^3/3, dt^2/2; dt^2/2, dt].
// Measurement noise: R = meas_sd^2 I (cluster-centre error: range noise,
// ray spacing, the near-side fit).
#pragma once
#include <Eigen/Core>

#include "common/geometry.hpp"
#include "common/params.hpp"

namespace ranav {

struct KalmanParams {
  double accel_sd = 1.5;     // m/s^2, white-noise acceleration (people start and turn)
  double meas_sd = 0.05;     // m, standard deviation of a cluster centre
  double init_vel_sd = 2.0;  // m/s, prior velocity spread of a new track
  void describe(ParamTable& t);
};

class ConstantVelocityKalman {
 public:
  /// Starts at position z with zero velocity and the prior spread.
  void init(const Vec2& z, const KalmanParams& p);
  /// Advances the state by dt seconds (dt <= 0 does nothing).
  void predict(double dt, const KalmanParams& p);
  /// Corrects with a measured position.
  void update(const Vec2& z, const KalmanParams& p);

  Vec2 position() const { return x_.head<2>(); }
  Vec2 velocity() const { return x_.tail<2>(); }
  const Eigen::Matrix4d& covariance() const { return P_; }

 private:
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Identity();
};

}  // namespace ranav
