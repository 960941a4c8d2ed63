// The safety check finds a collision on the first 2/3 of the trajectory
// and ignores one beyond it.
#include <catch2/catch.hpp>

#include "local_planner_test_util.hpp"
#include "planning/safety_check.hpp"

using namespace ranav;

TEST_CASE("the safety check fires on the checked part only", "[planning][safety]") {
  const UniformBspline s = test::straight_spline(9.0);  // rest to rest along +x
  SafetyCheckParams p;
  const double t_mid = s.start_time() + 0.5 * (s.end_time() - s.start_time());
  const Vec2 mid = s.position(t_mid);
  const OccupancyGrid near = test::disc_grid(mid, 0.3);
  const SafetyVerdict v = check_trajectory(s, s.start_time(), 2.0, near, p);
  REQUIRE(v.collision);
  CHECK(v.time < t_mid);
  CHECK((v.point - mid).norm() <= 0.35);
  // An obstacle beyond 2/3 of the duration is left to later replans.
  const Vec2 late = s.position(s.start_time() + 0.9 * (s.end_time() - s.start_time()));
  const OccupancyGrid far = test::disc_grid(late, 0.2);
  CHECK_FALSE(check_trajectory(s, s.start_time(), 2.0, far, p).collision);
  // Once the robot has passed the obstacle it no longer counts.
  CHECK_FALSE(check_trajectory(s, t_mid + 0.8, 2.0, near, p).collision);
}

TEST_CASE("the released safety check covers the last third once past it and the map's outside",
          "[planning][safety]") {
  const UniformBspline s = test::straight_spline(9.0);
  const double t0 = s.start_time(), T = s.end_time() - t0;
  const Vec2 late = s.position(t0 + 0.9 * T);
  const OccupancyGrid far = test::disc_grid(late, 0.2);
  SafetyCheckParams released;  // the default
  SafetyCheckParams ours = released;
  ours.check_remainder = false;
  ours.outside_map_blocked = false;
  const double past = t0 + 0.7 * T;  // the robot is past 2/3 of the trajectory
  CHECK_FALSE(check_trajectory(s, past, 2.0, far, ours).collision);
  const SafetyVerdict v = check_trajectory(s, past, 2.0, far, released);
  REQUIRE(v.collision);
  CHECK((v.point - late).norm() <= 0.25);
  // Before 2/3 both check up to 2/3 only: the late obstacle is left to replans.
  CHECK_FALSE(check_trajectory(s, t0, 2.0, far, released).collision);
  // A grid that ends at x = 4 (the trajectory leaves it at 4 m): outside is free for the former check.
  OccupancyGrid small(90, 200, 0.1, Vec2(-5, -10), 0);
  CHECK_FALSE(check_trajectory(s, t0, 2.0, small, ours).collision);
  const SafetyVerdict out = check_trajectory(s, t0, 2.0, small, released);
  REQUIRE(out.collision);
  CHECK(out.point.x() == Approx(4.0).margin(0.06));
}

TEST_CASE("the safety check samples every 0.01 s as released, or every 0.05 m / v_max",
          "[planning][safety]") {
  const UniformBspline s = test::straight_spline(9.0);
  const double t0 = s.start_time(), T = s.end_time() - t0;
  const OccupancyGrid g = test::disc_grid(s.position(t0 + 0.4 * T), 0.3);
  const double now = t0 + 0.013;
  SafetyCheckParams by_space;
  by_space.sample_step_s = 0.0;
  SafetyCheckParams by_time = by_space;
  by_time.sample_step_s = 0.01;
  const SafetyVerdict a = check_trajectory(s, now, 2.0, g, by_space);
  const SafetyVerdict b = check_trajectory(s, now, 2.0, g, by_time);
  REQUIRE(a.collision);
  REQUIRE(b.collision);
  const auto steps = [&](double t, double dt) { return (t - now) / dt; };
  CHECK(steps(a.time, 0.025) == Approx(std::round(steps(a.time, 0.025))).margin(1e-9));
  CHECK(steps(b.time, 0.01) == Approx(std::round(steps(b.time, 0.01))).margin(1e-9));
  // Both find the obstacle's edge within a coarse step.
  CHECK(std::abs(a.time - b.time) < 0.025);
}
