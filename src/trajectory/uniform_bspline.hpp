// Uniform cubic B-spline in 2-D (paper Section V-B; the trajectory
// representation of EGO-Planner, Zhou et al., RA-L 2021).
//
// Convention: N control points Q_0..Q_{N-1}, knot interval ts, start time t0.
// Segment k (k = 0..N-4) covers t in [t0 + k ts, t0 + (k+1) ts] and is shaped
// by Q_k..Q_{k+3}; the spline is defined on [t0, t0 + (N-3) ts]. The basis of
// Q_i peaks (weight 4/6) at t0 + (i-1) ts.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "common/geometry.hpp"
#include "trajectory/trajectory.hpp"

namespace ranav {

/// Control points as columns of a 2 x N matrix.
using ControlPoints = Eigen::Matrix<double, 2, Eigen::Dynamic>;

/// The degree of the splines used throughout (cubic); the first and last
/// kBsplineDegree control points fix the end states.
inline constexpr int kBsplineDegree = 3;

/// Control points of the derivative spline (eq. 12): (Q_{i+1} - Q_i) / ts,
/// one column fewer than `q`. Applied once: velocity; twice: acceleration;
/// three times: jerk.
ControlPoints derivative_control_points(const ControlPoints& q, double ts);

/// A uniform cubic B-spline over absolute time.
class UniformBspline : public Trajectory {
 public:
  /// Needs at least 4 control points and ts > 0 (throws std::invalid_argument).
  UniformBspline(ControlPoints q, double ts, double start_time = 0.0);

  const ControlPoints& control_points() const { return q_; }
  int num_control_points() const { return static_cast<int>(q_.cols()); }
  int num_segments() const { return num_control_points() - kBsplineDegree; }
  /// Knot interval.
  double ts() const { return ts_; }
  double duration() const { return num_segments() * ts_; }
  double start_time() const override { return t0_; }
  double end_time() const override { return t0_ + duration(); }

  /// Position, velocity, acceleration, jerk at absolute time t; outside the
  /// interval the end segment's polynomial is evaluated at the clamped time.
  Vec2 position(double t) const;
  Vec2 velocity(double t) const;
  Vec2 acceleration(double t) const;
  /// Jerk is constant on a segment; at a knot the later segment's is returned.
  Vec2 jerk(double t) const;

  /// Trajectory interface: clamps as documented in trajectory.hpp (start state
  /// before the start, end position at rest after the end).
  TrajectoryPoint sample(double t) const override;
  Vec2 sample_position(double t) const override;

  /// Velocity, acceleration and jerk control points (eq. 12).
  ControlPoints velocity_control_points() const { return derivative_control_points(q_, ts_); }
  ControlPoints acceleration_control_points() const;
  ControlPoints jerk_control_points() const;

  /// Positions at the N-2 knots t0 + k ts, k = 0..N-3.
  std::vector<Vec2> knot_points() const;

  /// Upper bound on |v| over the spline: max |V_i| (convex hull property).
  double max_velocity_hull() const;
  /// Upper bound on |a| over the spline: max |A_i| (convex hull property).
  double max_acceleration_hull() const;
  /// max |v| over the spline, exact to rounding: on each segment |v|^2 is a
  /// quartic, which peaks at an end or at a root of its cubic derivative.
  double max_velocity() const;
  /// max |a| over the spline, exact: a is linear on each segment, so |a|
  /// peaks at a knot.
  double max_acceleration() const;

  /// The same path with every knot interval multiplied by `ratio`
  /// (velocity / ratio, acceleration / ratio^2), same start time.
  UniformBspline time_scaled(double ratio) const;

 private:
  /// Segment index and local parameter s in [0, 1] for absolute time t.
  void locate(double t, int& k, double& s) const;

  ControlPoints q_;
  double ts_;
  double t0_;
};

}  // namespace ranav
