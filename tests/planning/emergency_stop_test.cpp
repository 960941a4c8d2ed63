// The emergency stop brakes at a_max, or holds the position as released EGO does.
#include <catch2/catch.hpp>

#include "planning/emergency_stop.hpp"

using namespace ranav;

TEST_CASE("the braking profile stops within v^2 / 2a at deceleration a_max", "[planning][stop]") {
  const Vec2 p(1.0, 2.0), v(1.2, -1.6);  // 2 m/s
  const double a_max = 3.0;
  const BrakingTrajectory b(p, v, 10.0, a_max);
  CHECK(b.end_time() == Approx(10.0 + 2.0 / 3.0));
  CHECK((b.stop_position() - p).norm() == Approx(4.0 / 6.0));
  CHECK((b.stop_position() - p).normalized().dot(v.normalized()) == Approx(1.0));
  Vec2 prev_v = b.sample(10.0).v;
  CHECK((prev_v - v).norm() < 1e-12);
  for (double t = 10.01; t < 11.0; t += 0.01) {
    const TrajectoryPoint s = b.sample(t);
    CHECK(s.a.norm() <= a_max + 1e-12);
    CHECK((s.v - prev_v).norm() / 0.01 <= a_max * 1.0001);
    prev_v = s.v;
  }
  CHECK(b.sample(12.0).v.norm() == 0.0);
}

TEST_CASE("EGO's stop holds the robot's position from the moment it is made", "[planning][stop]") {
  const Vec2 p(3.0, -1.0);
  const TrajectoryPtr hold = make_hold_trajectory(p, 5.0);
  CHECK(hold->start_time() == 5.0);
  for (double t : {5.0, 5.2, 7.0, 100.0}) {
    const TrajectoryPoint s = hold->sample(t);
    CHECK((s.p - p).norm() < 1e-12);
    CHECK(s.v.norm() < 1e-12);
    CHECK(s.a.norm() < 1e-12);
  }
}
