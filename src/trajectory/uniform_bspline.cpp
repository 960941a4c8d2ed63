#include "trajectory/uniform_bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ranav {

namespace {

// Golden-section steps for the per-segment speed maximum: the bracket shrinks
// by 0.618 per step, 60 steps reach double precision of s.
constexpr int kGoldenSteps = 60;

}  // namespace

ControlPoints derivative_control_points(const ControlPoints& q, double ts) {
  const Eigen::Index n = q.cols();
  if (n < 2) return ControlPoints(2, 0);
  // eq. 12: V_i = (Q_{i+1} - Q_i) / ts
  return (q.rightCols(n - 1) - q.leftCols(n - 1)) / ts;
}

UniformBspline::UniformBspline(ControlPoints q, double ts, double start_time)
    : q_(std::move(q)), ts_(ts), t0_(start_time) {
  if (q_.cols() < kBsplineDegree + 1)
    throw std::invalid_argument("UniformBspline: needs at least 4 control points, got " +
                                std::to_string(q_.cols()));
  if (!(ts_ > 0.0) || !std::isfinite(ts_))
    throw std::invalid_argument("UniformBspline: knot interval must be positive and finite");
}

void UniformBspline::locate(double t, int& k, double& s) const {
  const double u = (t - t0_) / ts_;
  const int last = num_segments() - 1;
  if (!(u > 0.0)) {  // also catches NaN
    k = 0;
    s = 0.0;
    return;
  }
  if (u >= num_segments()) {
    k = last;
    s = 1.0;
    return;
  }
  k = std::min(static_cast<int>(std::floor(u)), last);
  s = u - k;
}

Vec2 UniformBspline::position(double t) const {
  int k;
  double s;
  locate(t, k, s);
  const double s2 = s * s, s3 = s2 * s, m = 1.0 - s;
  const double b0 = m * m * m / 6.0;
  const double b1 = (3.0 * s3 - 6.0 * s2 + 4.0) / 6.0;
  const double b2 = (-3.0 * s3 + 3.0 * s2 + 3.0 * s + 1.0) / 6.0;
  const double b3 = s3 / 6.0;
  return b0 * q_.col(k) + b1 * q_.col(k + 1) + b2 * q_.col(k + 2) + b3 * q_.col(k + 3);
}

Vec2 UniformBspline::velocity(double t) const {
  int k;
  double s;
  locate(t, k, s);
  const double s2 = s * s, m = 1.0 - s;
  const double b0 = -0.5 * m * m;
  const double b1 = 1.5 * s2 - 2.0 * s;
  const double b2 = -1.5 * s2 + s + 0.5;
  const double b3 = 0.5 * s2;
  return (b0 * q_.col(k) + b1 * q_.col(k + 1) + b2 * q_.col(k + 2) + b3 * q_.col(k + 3)) / ts_;
}

Vec2 UniformBspline::acceleration(double t) const {
  int k;
  double s;
  locate(t, k, s);
  const double b0 = 1.0 - s;
  const double b1 = 3.0 * s - 2.0;
  const double b2 = -3.0 * s + 1.0;
  const double b3 = s;
  return (b0 * q_.col(k) + b1 * q_.col(k + 1) + b2 * q_.col(k + 2) + b3 * q_.col(k + 3)) /
         (ts_ * ts_);
}

Vec2 UniformBspline::jerk(double t) const {
  int k;
  double s;
  locate(t, k, s);
  return (-q_.col(k) + 3.0 * q_.col(k + 1) - 3.0 * q_.col(k + 2) + q_.col(k + 3)) /
         (ts_ * ts_ * ts_);
}

TrajectoryPoint UniformBspline::sample(double t) const {
  TrajectoryPoint out;
  if (t > end_time()) {
    out.p = position(end_time());
    return out;
  }
  const double tc = std::max(t, t0_);
  out.p = position(tc);
  out.v = velocity(tc);
  out.a = acceleration(tc);
  return out;
}

ControlPoints UniformBspline::acceleration_control_points() const {
  return derivative_control_points(velocity_control_points(), ts_);
}

ControlPoints UniformBspline::jerk_control_points() const {
  return derivative_control_points(acceleration_control_points(), ts_);
}

std::vector<Vec2> UniformBspline::knot_points() const {
  std::vector<Vec2> out;
  out.reserve(num_control_points() - 2);
  for (int k = 0; k + 2 < num_control_points(); ++k)
    out.push_back((q_.col(k) + 4.0 * q_.col(k + 1) + q_.col(k + 2)) / 6.0);
  return out;
}

double UniformBspline::max_velocity_hull() const {
  return velocity_control_points().colwise().norm().maxCoeff();
}

double UniformBspline::max_acceleration_hull() const {
  return acceleration_control_points().colwise().norm().maxCoeff();
}

double UniformBspline::max_velocity(int samples_per_segment) const {
  const int n = std::max(samples_per_segment, 1);
  double best = 0.0;
  for (int k = 0; k < num_segments(); ++k) {
    const double tk = t0_ + k * ts_;
    auto speed2 = [&](double s) { return velocity(tk + s * ts_).squaredNorm(); };
    int i_best = 0;
    double v_best = -1.0;
    for (int i = 0; i <= n; ++i) {
      const double v = speed2(static_cast<double>(i) / n);
      if (v > v_best) {
        v_best = v;
        i_best = i;
      }
    }
    // Refine inside the two sample intervals around the best sample.
    double lo = std::max(0.0, (i_best - 1.0) / n), hi = std::min(1.0, (i_best + 1.0) / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    double fa = speed2(a), fb = speed2(b);
    for (int it = 0; it < kGoldenSteps; ++it) {
      if (fa > fb) {
        hi = b;
        b = a;
        fb = fa;
        a = hi - g * (hi - lo);
        fa = speed2(a);
      } else {
        lo = a;
        a = b;
        fa = fb;
        b = lo + g * (hi - lo);
        fb = speed2(b);
      }
    }
    best = std::max({best, v_best, fa, fb});
  }
  return std::sqrt(best);
}

double UniformBspline::max_acceleration() const {
  // a is continuous at the knots, so evaluating each knot once (the last one
  // on the last segment) covers both ends of every segment.
  double best = 0.0;
  for (int k = 0; k <= num_segments(); ++k)
    best = std::max(best, acceleration(t0_ + k * ts_).norm());
  return best;
}

UniformBspline UniformBspline::time_scaled(double ratio) const {
  return UniformBspline(q_, ts_ * ratio, t0_);
}

}  // namespace ranav
