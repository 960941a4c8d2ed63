#include "control/plant.hpp"

#include <cmath>

#include "control/point_mass.hpp"

namespace ranav {

Plant::Plant(const PlantParams& params, RandomStream noise) : params_(params), noise_(noise) {}

bool Plant::ideal() const {
  return params_.actuation_tau_s <= 0.0 && params_.jerk_max <= 0.0 && params_.tracking_noise <= 0.0;
}

void Plant::advance_disturbance(double dt) {
  const double sigma = params_.tracking_noise;
  if (!started_) {
    w_ = Vec2(noise_.normal(0.0, sigma), noise_.normal(0.0, sigma));
    started_ = true;
    return;
  }
  // Exact OU step: the stationary standard deviation stays sigma for any dt.
  const double rho = std::exp(-dt / params_.tracking_noise_tau_s);
  const double s = sigma * std::sqrt(1.0 - rho * rho);
  w_ = rho * w_ + Vec2(noise_.normal(0.0, s), noise_.normal(0.0, s));
}

Vec2 Plant::next_velocity(const Vec2& v, const Vec2& a_cmd, double dt) {
  if (ideal()) {
    a_ = a_cmd;
    return PointMass::next_velocity(v, a_cmd, dt, params_.a_max, params_.v_max);
  }
  const Vec2 a0 = a_;
  const double tau = params_.actuation_tau_s;
  const double decay = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
  const Vec2 target = a_cmd + (a0 - a_cmd) * decay;
  const Vec2 change = target - a0;
  const double limit = params_.jerk_max * dt;
  Vec2 mean;
  if (params_.jerk_max > 0.0 && change.norm() > limit) {
    // A ramp at the jerk limit: the mean over the step is the midpoint.
    a_ = a0 + clamp_norm(change, limit);
    mean = 0.5 * (a0 + a_);
  } else {
    // The lag integrated exactly over the step (the command held).
    a_ = target;
    mean = tau > 0.0 ? Vec2(a_cmd + (a0 - a_cmd) * (tau * (1.0 - decay) / dt)) : a_cmd;
  }
  Vec2 dv = clamp_norm(mean, params_.a_max) * dt;
  if (params_.tracking_noise > 0.0) {
    advance_disturbance(dt);
    dv += w_ * dt;
  }
  return clamp_norm(v + dv, params_.v_max);
}

}  // namespace ranav
