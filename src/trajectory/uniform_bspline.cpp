#include "trajectory/uniform_bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ranav {

namespace {

// Bisection steps for a root of the speed's derivative: the bracket halves
// per step, 54 steps from [0, 1] reach double precision of s.
constexpr int kBisectionSteps = 54;

// The roots of c2 s^2 + c1 s + c0 strictly inside (0, 1), ascending; returns
// how many were written to `out`.
int roots_in_unit(double c2, double c1, double c0, double out[2]) {
  double r[2];
  int n = 0;
  if (c2 == 0.0) {
    if (c1 != 0.0) r[n++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc >= 0.0) {
      // The stable form: q has the sign of c1, so no cancellation.
      const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
      r[n++] = q / c2;
      if (q != 0.0) r[n++] = c0 / q;
    }
  }
  if (n == 2 && r[1] < r[0]) std::swap(r[0], r[1]);
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (r[i] > 0.0 && r[i] < 1.0 && (kept == 0 || r[i] > out[kept - 1])) out[kept++] = r[i];
  return kept;
}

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

Vec2 UniformBspline::sample_position(double t) const {
  return position(t > end_time() ? end_time() : std::max(t, t0_));  // as sample() clamps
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

double UniformBspline::max_velocity() const {
  // On segment k the velocity is the quadratic B-spline of V_k, V_k+1, V_k+2:
  // v(s) = A + B s + C s^2, so |v|^2 is a quartic whose derivative 2 v.v' is
  // the cubic g below, and |v| peaks at s = 0, s = 1 or a root of g. The
  // stationary points of g cut [0, 1] into pieces on which g is monotone; a
  // piece whose ends differ in sign holds one root, found by bisection.
  const ControlPoints v = velocity_control_points();
  double best = 0.0;
  for (int k = 0; k < num_segments(); ++k) {
    const Vec2 a = 0.5 * (v.col(k) + v.col(k + 1)), b = v.col(k + 1) - v.col(k);
    const Vec2 c = 0.5 * (v.col(k) - 2.0 * v.col(k + 1) + v.col(k + 2));
    const double g3 = 2.0 * c.dot(c), g2 = 3.0 * b.dot(c), g1 = b.dot(b) + 2.0 * a.dot(c), g0 = a.dot(b);
    const auto g = [&](double s) { return ((g3 * s + g2) * s + g1) * s + g0; };
    const auto speed2 = [&](double s) { return (a + s * (b + s * c)).squaredNorm(); };
    double cuts[4] = {0.0, 0.0, 0.0, 0.0};
    int n = 1 + roots_in_unit(3.0 * g3, 2.0 * g2, g1, cuts + 1);
    cuts[n++] = 1.0;
    for (int i = 0; i < n; ++i) best = std::max(best, speed2(cuts[i]));
    for (int i = 0; i + 1 < n; ++i) {
      double lo = cuts[i], hi = cuts[i + 1];
      const double g_lo = g(lo), g_hi = g(hi);
      if (!((g_lo < 0.0 && g_hi > 0.0) || (g_lo > 0.0 && g_hi < 0.0))) continue;
      for (int it = 0; it < kBisectionSteps; ++it) {
        const double mid = 0.5 * (lo + hi);
        if ((g(mid) > 0.0) == (g_lo > 0.0))
          lo = mid;
        else
          hi = mid;
      }
      best = std::max(best, speed2(0.5 * (lo + hi)));
    }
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
