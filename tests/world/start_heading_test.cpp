// Headings decided at the start: toward the robot, or toward where a walker
// at its speed meets a robot that keeps its velocity.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/scenes.hpp"
#include "world/start_heading.hpp"
#include "world/world.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {

Obstacle aiming_person(const std::string& id, Vec2 c, double trigger_distance, Motion::HeadingMode mode,
                       double speed, double delay = 0.0) {
  Obstacle o = sudden_person(id, c, distance_trigger(trigger_distance), 0.0, speed, delay);
  o.behaviour.motion.heading_mode = mode;
  return o;
}

/// Flies the robot at `v` for `steps` and returns the smallest distance between its centre and person 0's.
double closest_approach(World& w, const Vec2& v, long steps) {
  double best = std::numeric_limits<double>::infinity();
  for (long k = 0; k < steps; ++k) {
    w.set_robot_velocity(v);
    w.step();
    best = std::min(best, (w.robot_position() - w.obstacle_states()[0].p).norm());
  }
  return best;
}

}  // namespace

TEST_CASE("intercept_heading solves |r(delay + s) - p| = w s for the earliest s", "[world][heading]") {
  // Robot at (0, 0) flying +x at 1 m/s, walker at (10, 5) at 1 m/s: it meets
  // the robot at (x, 0) with |(x, 0) - (10, 5)| = x, i.e. x = 6.25.
  const auto h = intercept_heading(Vec2(10, 5), 1.0, 0.0, Vec2(0, 0), Vec2(1, 0));
  REQUIRE(h);
  CHECK(*h == Approx(std::atan2(-5.0, 6.25 - 10.0)));
  // With a delay of 1 s the robot is at (1, 0) when the walk begins:
  // |(x, 0) - (10, 5)| = x - 1 gives x = 124 / 18.
  const auto hd = intercept_heading(Vec2(10, 5), 1.0, 1.0, Vec2(0, 0), Vec2(1, 0));
  REQUIRE(hd);
  CHECK(*hd == Approx(std::atan2(-5.0, 124.0 / 18.0 - 10.0)));
  // A robot flying away faster than the walker cannot be met; a standing robot is met where it is.
  CHECK_FALSE(intercept_heading(Vec2(-5, 0), 1.0, 0.0, Vec2(0, 0), Vec2(3, 0)));
  CHECK_FALSE(intercept_heading(Vec2(10, 5), 0.0, 0.0, Vec2(0, 0), Vec2(1, 0)));
  const auto still = intercept_heading(Vec2(3, 4), 1.0, 0.0, Vec2(0, 0), Vec2(0, 0));
  REQUIRE(still);
  CHECK(*still == Approx(toward_robot_heading(Vec2(3, 4), Vec2(0, 0))));
}

TEST_CASE("an intercepting walker meets a robot flying a straight line at constant speed within 0.1 m",
          "[world][heading]") {
  struct Case {
    Vec2 person;
    double speed, delay, robot_speed;
  };
  for (const Case& c : {Case{Vec2(10, 5), 1.2, 0.0, 1.5}, Case{Vec2(12, -4), 1.5, 0.5, 2.0},
                        Case{Vec2(6, 6), 2.0, 0.0, 1.0}}) {
    INFO("person at " << c.person.transpose() << " speed " << c.speed << " delay " << c.delay);
    Scenario s = empty_scenario();
    s.obstacles.push_back(aiming_person("p", c.person, 8.0, Motion::HeadingMode::Intercept, c.speed, c.delay));
    World w(s);
    CHECK(closest_approach(w, Vec2(c.robot_speed, 0), 2000) < 0.1);
  }
}

TEST_CASE("toward_robot walks at where the robot was at the trigger, intercept falls back to it",
          "[world][heading]") {
  for (const auto mode : {Motion::HeadingMode::TowardRobot, Motion::HeadingMode::Intercept}) {
    Scenario s = empty_scenario();
    // Behind the robot, which flies away at 3 m/s: no intercept exists for a 1 m/s walker.
    s.obstacles.push_back(aiming_person("p", Vec2(-3, 2), 4.0, mode, 1.0));
    World w(s);
    Vec2 robot_at_trigger = w.robot_position();
    while (!w.obstacle_states()[0].started) {
      robot_at_trigger = w.robot_position();
      w.set_robot_velocity(Vec2(3, 0));
      w.step();
    }
    for (int k = 0; k < 50; ++k) w.step();
    const Vec2 walked = w.obstacle_states()[0].p - Vec2(-3, 2);
    const Vec2 aim = (robot_at_trigger - Vec2(-3, 2)).normalized();
    CHECK(walked.normalized().isApprox(aim, 1e-9));
  }
}

TEST_CASE("a heading jitter is added to the decided heading", "[world][heading]") {
  Scenario s = empty_scenario();
  Obstacle o = aiming_person("p", Vec2(4, 3), 10.0, Motion::HeadingMode::TowardRobot, 1.0);
  o.behaviour.motion.heading = deg2rad(30);  // what draw_trial leaves after a heading_jitter_deg draw of 30
  s.obstacles.push_back(o);
  World w(s);
  for (int k = 0; k < 20; ++k) w.step();
  const Vec2 walked = w.obstacle_states()[0].p - Vec2(4, 3);
  CHECK(std::atan2(walked.y(), walked.x()) == Approx(std::atan2(-3.0, -4.0) + deg2rad(30)));
}
