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
