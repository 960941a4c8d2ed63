// Synthetic grids and splines for the local-planner unit tests.
#pragma once
#include "planning/occupancy_lookup.hpp"
#include "trajectory/bspline_fit.hpp"

namespace ranav::test {

/// A 40 x 20 m grid at 0.1 m with its lower-left corner at (-5, -10) and a
/// blocked disc of `radius` at `center`.
inline OccupancyGrid disc_grid(const Vec2& center, double radius) {
  OccupancyGrid g(400, 200, 0.1, Vec2(-5, -10), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if ((g.cell_center({x, y}) - center).norm() <= radius) g(x, y) = 1;
  return g;
}

/// The straight spline from (0, 0) to (length, 0) at rest at both ends,
/// samples every 0.4 m, ts 0.24 s (EGO's defaults).
inline UniformBspline straight_spline(double length) {
  std::vector<Vec2> pts;
  const int k = static_cast<int>(length / 0.4);
  for (int i = 0; i <= k; ++i) pts.push_back(Vec2(length * i / k, 0.0));
  return fit_uniform_bspline(pts, Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), 0.24);
}

/// Smallest distance from the spline's samples to `center`.
inline double min_distance(const UniformBspline& s, const Vec2& center) {
  double d = 1e9;
  for (double t = s.start_time(); t <= s.end_time(); t += 0.005)
    d = std::min(d, (s.position(t) - center).norm());
  return d;
}

}  // namespace ranav::test

#include <cmath>

#include "sensing/scan.hpp"

namespace ranav::test {

/// A noiseless 360 deg scan from `origin` of one disc of class `cls`.
inline Scan disc_scan(double t, const Vec2& origin, const Vec2& center, double radius,
                      SemanticClass cls, double range = 10.0, int rays = 720) {
  Scan s;
  s.t = t;
  s.origin = origin;
  s.range_max = range;
  for (int i = 0; i < rays; ++i) {
    ScanRay r;
    r.angle = -kPi + 2.0 * kPi * i / rays;
    const Vec2 d = unit(r.angle);
    const Vec2 oc = origin - center;
    const double b = oc.dot(d), c = oc.squaredNorm() - radius * radius;
    const double disc = b * b - c;
    double hit = range;
    if (disc >= 0.0) {
      const double t0 = -b - std::sqrt(disc);
      if (t0 > 0.0 && t0 < range) hit = t0;
    }
    r.hit = hit < range;
    r.range = hit;
    r.point = origin + d * hit;
    r.object_id = r.hit ? 0 : -1;
    r.cls = r.hit ? cls : SemanticClass::Unknown;
    s.rays.push_back(r);
  }
  return s;
}

}  // namespace ranav::test
