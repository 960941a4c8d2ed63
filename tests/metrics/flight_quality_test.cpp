#include <catch2/catch.hpp>

#include "metrics/flight_quality.hpp"

using namespace ranav;

TEST_CASE("minimum flight time: accelerate at a_max to v_max, then cruise", "[metrics][flight]") {
  // v_max 2, a_max 3: the ramp is 2/3 m in 2/3 s.
  CHECK(min_flight_time(0.0, 2, 3) == 0.0);
  CHECK(min_flight_time(0.5, 2, 3) == Approx(std::sqrt(1.0 / 3.0)));
  CHECK(min_flight_time(2.0 / 3.0, 2, 3) == Approx(2.0 / 3.0));
  // The paper's scene 1: 12 m less the 0.3 m tolerance, 6.18 s (README: "6.2 s").
  CHECK(min_flight_time(11.7, 2, 3) == Approx(2.0 / 3.0 + (11.7 - 2.0 / 3.0) / 2.0));
}

TEST_CASE("lateral reversals count sign changes outside the dead band", "[metrics][flight]") {
  FlightQuality q(Vec2(0, 0), Vec2(10, 0), 0.01, 0.1);
  // Along the line, then left, a wobble inside the band, left again, right, left.
  for (double vy : {0.0, 0.5, 0.05, -0.05, 0.3, -0.4, -0.09, 0.2}) q.add_velocity(Vec2(1.0, vy));
  CHECK(q.lateral_reversals() == 2);  // +0.3 -> -0.4, -0.4 -> +0.2; the +-0.05 wobble is inside the band
  const auto j = q.to_json(20.0, 5.0, 2.0, 3.0, 0.0);
  CHECK(j["lateral_reversals_per_10m"].get<double>() == Approx(1.0));  // 2 over 20 m
  CHECK(j["path_ratio"].get<double>() == Approx(2.0));                  // 20 m for a 10 m line
}

TEST_CASE("the lateral direction is taken across the start-goal line, whatever its heading", "[metrics][flight]") {
  // Line along +y: lateral is -x. Velocity along the line never reverses.
  FlightQuality q(Vec2(1, 1), Vec2(1, 6), 0.01, 0.1);
  for (double vy : {1.0, 2.0, -1.0, 2.0}) q.add_velocity(Vec2(0.0, vy));
  CHECK(q.lateral_reversals() == 0);
  for (double vx : {0.5, -0.5}) q.add_velocity(Vec2(vx, 1.0));
  CHECK(q.lateral_reversals() == 1);
}

TEST_CASE("integral of squared jerk by hand: a constant acceleration only jerks at its start and end",
          "[metrics][flight]") {
  const double dt = 0.01;
  FlightQuality q(Vec2(0, 0), Vec2(10, 0), dt, 0.1);
  // From rest, a = 2 m/s^2 for 10 steps, then constant velocity.
  for (int k = 1; k <= 10; ++k) q.add_velocity(Vec2(2.0 * k * dt, 0));
  for (int k = 0; k < 5; ++k) q.add_velocity(Vec2(0.2, 0));
  // Two jumps of the acceleration by 2 m/s^2, each (2 / dt)^2 * dt = 4 / dt.
  CHECK(q.jerk_squared_integral() == Approx(2.0 * 4.0 / dt));
}

TEST_CASE("time ratio: flight time over the minimum time to within the goal tolerance", "[metrics][flight]") {
  FlightQuality q(Vec2(0, 0), Vec2(12, 0), 0.01, 0.1);
  const double t_min = min_flight_time(11.7, 2, 3);
  const auto j = q.to_json(12.0, 2.0 * t_min, 2.0, 3.0, 0.3);
  CHECK(j["time_ratio"].get<double>() == Approx(2.0));
  CHECK(j["lateral_reversals_per_10m"].get<double>() == 0.0);
}
