// The robot's plant: what turns the tracking controller's commanded
// acceleration into motion. The ideal plant is the point mass itself (the
// achieved acceleration is the command). A real quadrotor reaches a commanded
// acceleration only by tilting, through its attitude loop: the achieved
// acceleration follows the command through a first-order lag with time
// constant tau, at a rate bounded by jerk_max, and a disturbance (wind,
// thrust error) may push it off the reference (docs/reaction.md).
//
// Per step of length dt under a command c held over the step:
//   lag:   a* = c + (a_k - c) exp(-dt / tau)          (exact for a held c)
//   jerk:  a_{k+1} = a_k + clamp(a* - a_k, jerk_max dt)
//   speed: v_{k+1} = clamp(v_k + clamp(m_k, a_max) dt + w_k dt, v_max)
// where m_k, the mean achieved acceleration over the step, is the lag's exact
// integral c + (a_k - c) tau (1 - exp(-dt / tau)) / dt when the jerk limit
// does not bind, and the ramp's midpoint (a_k + a_{k+1}) / 2 when it does.
// with w an Ornstein-Uhlenbeck disturbance of standard deviation sigma and
// correlation time tau_w, drawn from the trial's own stream.
#pragma once
#include "common/geometry.hpp"
#include "common/rng.hpp"

namespace ranav {

/// The plant's parameters (from the scenario's robot block).
struct PlantParams {
  double a_max = 3.0;              // m/s^2
  double v_max = 2.0;              // m/s
  double actuation_tau_s = 0.0;    // s, 0: the achieved acceleration is the command
  double jerk_max = 0.0;           // m/s^3, 0: no limit
  double tracking_noise = 0.0;     // m/s^2, standard deviation of the disturbance, 0: none
  double tracking_noise_tau_s = 0.5;  // s
};

class Plant {
 public:
  /// `noise` is used only when params.tracking_noise > 0.
  Plant(const PlantParams& params, RandomStream noise);

  /// The velocity at the end of a step of `dt` under the command `a_cmd`
  /// from velocity `v`; advances the achieved acceleration and the disturbance.
  Vec2 next_velocity(const Vec2& v, const Vec2& a_cmd, double dt);

  /// The achieved acceleration at the end of the last step (the command
  /// itself for the ideal plant).
  const Vec2& acceleration() const { return a_; }
  /// The disturbance acceleration of the last step.
  const Vec2& disturbance() const { return w_; }
  /// True when the plant is the bare point mass.
  bool ideal() const;

 private:
  void advance_disturbance(double dt);

  PlantParams params_;
  RandomStream noise_;
  Vec2 a_ = Vec2::Zero();
  Vec2 w_ = Vec2::Zero();
  bool started_ = false;  // the disturbance has been drawn from its stationary law
};

}  // namespace ranav
