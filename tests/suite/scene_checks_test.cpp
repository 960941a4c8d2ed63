#include <catch2/catch.hpp>

#include "suite/scene_checks.hpp"
#include "tests/support/scenes.hpp"

using namespace ranav;

namespace {

Scenario small_world() {
  Scenario s = test::empty_scenario();
  s.bounds_min = Vec2(-3, -5);
  s.bounds_max = Vec2(15, 5);
  s.robot.goal = Vec2(12, 0);
  return s;
}

Obstacle walker(Vec2 from, Vec2 to) {
  Obstacle o = test::circle("w", SemanticClass::Person, from, 0.25);
  o.behaviour.kind = Behaviour::Kind::Dynamic;
  o.behaviour.motion.waypoints = {to};
  o.behaviour.motion.speed = 1.0;
  return o;
}

}  // namespace

TEST_CASE("the static path check finds a way round, and none through a closed wall", "[suite][checks]") {
  Scenario s = small_world();
  // A wall across the street with a 1 m gap at its top end: passable.
  s.obstacles.push_back(test::box("w", SemanticClass::Wall, Vec2(6, -0.5), Vec2(0.2, 4.5)));
  CHECK(static_path_exists(s));
  CHECK(scene_check_failure(s, 0.0).find("segment") != std::string::npos);  // it crosses the line
  // Closed from bound to bound: no path.
  s.obstacles[0].shape.half_extent = Vec2(0.2, 5.0);
  s.obstacles[0].shape.center = Vec2(6, 0);
  CHECK_FALSE(static_path_exists(s));
  CHECK(scene_check_failure(s, 0.5) == "no path from start to goal on the static map");
  // A walker across the street does not block the static map (it moves).
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 4))};
  CHECK(static_path_exists(s));
}

TEST_CASE("the line check keeps the robot radius plus the clearance free", "[suite][checks]") {
  Scenario s = small_world();
  s.obstacles.push_back(test::circle("t", SemanticClass::Tree, Vec2(6, 1.0), 0.3));  // 0.7 m from the line
  CHECK(scene_check_failure(s, 0.49).empty());
  CHECK(scene_check_failure(s, 0.51).find("'t' is within") != std::string::npos);
}

TEST_CASE("walker paths stay inside the bounds, clear of static obstacles and of start and goal", "[suite][checks]") {
  Scenario s = small_world();
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 4))};
  CHECK(scene_check_failure(s, 0.5).empty());
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 6))};
  CHECK(scene_check_failure(s, 0.5).find("leaves the bounds") != std::string::npos);
  s.obstacles = {walker(Vec2(0.3, -4), Vec2(0.3, 4))};
  CHECK(scene_check_failure(s, 0.0).find("start or goal") != std::string::npos);
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 4)), test::box("car", SemanticClass::Vehicle, Vec2(6, 2.5), Vec2(2, 0.9))};
  CHECK(scene_check_failure(s, 0.5).find("walks into 'car'") != std::string::npos);
  // A heading without waypoints has no end to check.
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 4))};
  s.obstacles[0].behaviour.motion.waypoints.clear();
  CHECK(scene_check_failure(s, 0.5).find("no waypoints") != std::string::npos);
}

TEST_CASE("path variants cover the heading jitter and the position jitter", "[suite][checks]") {
  Scenario s = small_world();
  s.obstacles = {walker(Vec2(6, -4), Vec2(6, 4))};
  CHECK(path_variants(s, s.obstacles[0]).size() == 1);
  Randomization h;
  h.obstacle = "w";
  h.field = "heading_jitter_deg";
  h.a = -20;
  h.b = 20;
  Randomization p = h;
  p.field = "position_jitter";
  p.a = -0.1;
  p.b = 0.1;
  s.randomize = {h, p};
  const auto v = path_variants(s, s.obstacles[0]);
  REQUIRE(v.size() == 20);
  // The first: rotated by -20 degrees about its (shifted) start.
  const Vec2 start(5.9, -4.1), end = start + Vec2(8.0 * std::sin(deg2rad(20)), 8.0 * std::cos(deg2rad(20)));
  CHECK((v[0][0] - start).norm() < 1e-12);
  CHECK((v[0][1] - end).norm() < 1e-12);
  // 20 degrees over 8 m swings the end 2.7 m sideways: a walker along the
  // side bound that stays inside it unjittered is caught by its jittered
  // variants only.
  s.obstacles = {walker(Vec2(2, 4.4), Vec2(10, 4.4))};
  const std::vector<Randomization> jitter = s.randomize;
  s.randomize.clear();
  CHECK(scene_check_failure(s, 0.5).empty());
  s.randomize = jitter;
  CHECK(scene_check_failure(s, 0.5).find("leaves the bounds") != std::string::npos);
}
