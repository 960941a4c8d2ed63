// Collisions, bounds and clearance.
#include <catch2/catch.hpp>

#include "tests/support/scenes.hpp"
#include "world/world.hpp"

using namespace ranav;
using namespace ranav::test;

TEST_CASE("the robot flying into a rotated building collides with it, at the first step of overlap",
          "[world][collision]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(box("tower", SemanticClass::Building, Vec2(5, 0), Vec2(1, 1), kPi / 4));
  World w(s);
  // The rotated box's left corner is at x = 5 - sqrt(2); the disc touches it at x = 5 - sqrt(2) - 0.2.
  const double touch = 5.0 - std::sqrt(2.0) - s.robot.radius;
  long k = 0;
  while (!w.collision() && k++ < 1000) {
    CHECK(w.robot_position().x() < touch + 1e-6);
    CHECK(w.clearance() > 0.0);
    w.set_robot_velocity(Vec2(1.0, 0.0));
    w.step();
  }
  REQUIRE(w.collision());
  CHECK(w.collision()->id == "tower");
  CHECK(w.collision()->cls == SemanticClass::Building);
  CHECK(w.robot_position().x() >= touch - 1e-6);
  CHECK(w.robot_position().x() < touch + 0.01 + 1e-6);
}

TEST_CASE("a walking person who runs into a hovering robot is a collision", "[world][collision]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(heading_walker("walker", Vec2(0, 5), -kPi / 2, 1.0));
  World w(s);
  long k = 0;
  while (!w.collision() && k++ < 1000) w.step();
  REQUIRE(w.collision());
  CHECK(w.collision()->id == "walker");
  // Touches when the centres are 0.5 m apart: 4.5 m of walking.
  CHECK(w.time() == Approx(4.5).margin(0.011));
}

TEST_CASE("passing a polygon within its Box2D skin is not a collision, clearance is exact", "[world][collision]") {
  Scenario s = empty_scenario();
  // A triangle whose top edge is y = -0.205: the robot disc on y = 0 passes 5 mm above it.
  s.obstacles.push_back(polygon("rock", SemanticClass::Unknown, {Vec2(2, -2), Vec2(6, -2), Vec2(4, -0.205)}));
  World w(s);
  double min_c = w.clearance();
  for (int k = 0; k < 400; ++k) {
    w.set_robot_velocity(Vec2(1.0, 0.0));
    w.step();
    min_c = std::min(min_c, w.clearance());
    REQUIRE_FALSE(w.collision());
  }
  CHECK(min_c == Approx(0.005).margin(1e-6));
}

TEST_CASE("polygons with more vertices than Box2D allows still collide everywhere", "[world][collision]") {
  Scenario s = empty_scenario();
  std::vector<Vec2> ring;
  for (int i = 0; i < 12; ++i) ring.push_back(Vec2(5, 0) + 1.0 * unit(2 * kPi * i / 12.0));
  s.obstacles.push_back(polygon("dodecagon", SemanticClass::Unknown, ring));
  s.robot.start = Vec2(5, -3);  // approach from below, through the far fan pieces
  World w(s);
  long k = 0;
  while (!w.collision() && k++ < 1000) {
    w.set_robot_velocity(Vec2(0.0, 1.0));
    w.step();
  }
  REQUIRE(w.collision());
  CHECK(w.collision()->id == "dodecagon");
  CHECK(w.robot_position().y() == Approx(-1.0 - 0.2).margin(0.011));
}

TEST_CASE("leaving the bounds is a collision with \"bounds\"", "[world][collision]") {
  Scenario s = empty_scenario();
  s.bounds_min = Vec2(-1, -1);
  s.bounds_max = Vec2(1, 1);
  World w(s);
  long k = 0;
  while (!w.collision() && k++ < 1000) {
    w.set_robot_velocity(Vec2(0.0, -2.0));
    w.step();
  }
  REQUIRE(w.collision());
  CHECK(w.collision()->id == "bounds");
  CHECK(w.collision()->obstacle == -1);
  CHECK(w.robot_position().y() < -1.0);
}

TEST_CASE("clearance is the exact distance from the disc to the nearest footprint", "[world][clearance]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(circle("tree", SemanticClass::Tree, Vec2(3, 4), 1.0));
  s.obstacles.push_back(box("wall", SemanticClass::Wall, Vec2(0, -10), Vec2(5, 0.5)));
  World w(s);
  CHECK(w.clearance() == Approx(5.0 - 1.0 - 0.2).epsilon(1e-12));
  CHECK(w.nearest_obstacle() == 0);
  CHECK(w.clearance_to(1) == Approx(9.5 - 0.2).epsilon(1e-12));
}

TEST_CASE("a degenerate obstacle is an input error naming it", "[world]") {
  Scenario s = empty_scenario();
  s.obstacles.push_back(polygon("flat", SemanticClass::Wall, {Vec2(0, 5), Vec2(1, 5), Vec2(2, 5)}));
  CHECK_THROWS_WITH(World(s), Catch::Contains("flat"));
}
