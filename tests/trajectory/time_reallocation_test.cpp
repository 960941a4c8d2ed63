// EGO's released time reallocation: its per-axis feasibility ratio and its
// non-uniform lengthenTime, checked against values worked out by hand.
#include <catch2/catch.hpp>

#include "trajectory/time_reallocation.hpp"

using namespace ranav;

namespace {

/// 12 control points along x, 0.6 m apart at ts 0.2 s: 3 m/s on the hull.
UniformBspline fast_line() {
  ControlPoints q(2, 12);
  for (int i = 0; i < 12; ++i) q.col(i) = Vec2(0.6 * i, 0.1 * (i % 3));
  return UniformBspline(q, 0.2, 1.0);
}

}  // namespace

TEST_CASE("a lengthened B-spline with the ratio 1 is the uniform one", "[bspline][time]") {
  const UniformBspline s = fast_line();
  const NonUniformBspline same = lengthen_time(s, 1.0);
  CHECK(same.start_time() == Approx(s.start_time()));
  CHECK(same.end_time() == Approx(s.end_time()));
  for (double t = s.start_time(); t <= s.end_time(); t += 0.013)
    CHECK((same.position(t) - s.position(t)).norm() < 1e-12);
}

TEST_CASE("lengthenTime stretches the interior knots only", "[bspline][time]") {
  const UniformBspline s = fast_line();
  const NonUniformBspline longer = lengthen_time(s, 1.5);
  // 12 control points: knots u_0 .. u_15; u_5 .. u_10 (5 intervals) last 1.5 x longer.
  REQUIRE(longer.knots.size() == 16);
  for (int i = 0; i <= 5; ++i) CHECK(longer.knots[i] == Approx(1.0 + (i - 3) * 0.2));
  CHECK(longer.knots[10] - longer.knots[5] == Approx(1.5 * 5 * 0.2));
  CHECK(longer.knots[15] - longer.knots[10] == Approx(5 * 0.2));
  CHECK(longer.end_time() - longer.start_time() == Approx(s.duration() + 0.5 * 5 * 0.2));
  // The curve starts and ends where it did: the end points' knots move together.
  CHECK((longer.position(longer.start_time()) - s.position(s.start_time())).norm() < 1e-12);
  CHECK((longer.position(longer.end_time()) - s.position(s.end_time())).norm() < 1e-12);
}

TEST_CASE("EGO's feasibility ratio reads the per-axis control hull", "[bspline][time]") {
  TimeReallocationParams p;  // 2 m/s, 3 m/s^2, 5 %
  const UniformBspline s = fast_line();
  // The x velocity control points are 0.6 / 0.2 = 3 m/s: ratio 1.5 (the
  // acceleration points, |0.1 - 2 x 0.2 + 0| / 0.04 = 7.5 m/s^2 in y at most,
  // give sqrt(7.5 / 3) = 1.58).
  CHECK(hull_feasibility_ratio(s, p) == Approx(std::sqrt(7.5 / 3.0)));
  ControlPoints q(2, 8);
  for (int i = 0; i < 8; ++i) q.col(i) = Vec2(0.3 * i, 0.3 * i);  // 2.1 m/s, 1.5 per axis
  CHECK(hull_feasibility_ratio(UniformBspline(q, 0.2), p) == 1.0);
  for (int i = 0; i < 8; ++i) q.col(i) = Vec2(0.5 * i, 0.0);  // 2.5 m/s along x, no acceleration
  // EGO's acceleration maximum starts at -1: sqrt(1 / 3) < 1.25 does not bind.
  CHECK(hull_feasibility_ratio(UniformBspline(q, 0.2), p) == Approx(1.25));
}

TEST_CASE("EGO's reallocation keeps the segment count and the boundary state",
          "[bspline][time]") {
  TimeReallocationParams p;
  p.check = "hull_per_axis";
  p.stretch = "lengthen_interior";
  UniformBspline s = fast_line();
  const int n = s.num_control_points();
  const double T = s.duration();
  BoundaryDerivatives bd;
  bd.start_vel = Vec2(1.0, 0.0);
  bd.end_vel = Vec2(1.5, 0.0);
  const TimeReallocation r = reallocate_time(s, p, &bd);
  REQUIRE(r.stretched);
  CHECK(r.ratio == Approx(std::sqrt(7.5 / 3.0)));
  CHECK(s.num_control_points() == n);
  // Only the interior knot span u_5 .. u_10 (5 intervals) is stretched.
  CHECK(s.duration() == Approx(T + (r.ratio - 1.0) * 5 * 0.2));
  CHECK(s.start_time() == Approx(1.0));
  // The least-squares refit (EGO's too) holds the boundary velocities closely, not exactly.
  const UniformBspline before = fast_line();
  const double v0_before = (before.velocity(before.start_time()) - bd.start_vel).norm();
  const double v1_before = (before.velocity(before.end_time()) - bd.end_vel).norm();
  CHECK((s.velocity(s.start_time()) - bd.start_vel).norm() < 0.05 * v0_before);
  CHECK((s.velocity(s.end_time()) - bd.end_vel).norm() < 0.05 * v1_before);
}
