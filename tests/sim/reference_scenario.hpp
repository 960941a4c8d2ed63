// The reference scenario of the determinism tests: buildings, a looping
// walker, a sudden-start person beside the straight line whose trigger
// distance and speed are drawn per trial, and sensor noise, so the hash covers
// the world, the sensor stream, draw_trial and the controller.
#pragma once
#include "tests/world/make_scenario.hpp"

namespace ranav::test {

inline Scenario reference_scenario() {
  Scenario s = empty_scenario("reference");
  s.robot.goal = Vec2(24, 3);
  s.sensor.range_noise = 0.02;
  s.obstacles.push_back(box("block_a", SemanticClass::Building, Vec2(8, 6), Vec2(2, 1.5), 0.3));
  s.obstacles.push_back(polygon("kiosk", SemanticClass::Unknown, {Vec2(14, -5), Vec2(17, -5), Vec2(16, -3)}));
  s.obstacles.push_back(circle("oak", SemanticClass::Tree, Vec2(20, 7), 0.8));
  Obstacle walker = circle("walker", SemanticClass::Person, Vec2(4, -4), 0.3);
  walker.behaviour.kind = Behaviour::Kind::Dynamic;
  walker.behaviour.motion.waypoints = {Vec2(6, -4), Vec2(6, -2)};
  walker.behaviour.motion.end = Motion::End::Loop;
  walker.behaviour.motion.speed = 1.1;
  s.obstacles.push_back(walker);
  s.obstacles.push_back(sudden_person("sudden", Vec2(15, 3.5), distance_trigger(5.0), -kPi / 2, 1.3));
  Randomization dist;
  dist.obstacle = "sudden";
  dist.field = "trigger_distance";
  dist.a = 3.0;
  dist.b = 8.0;
  s.randomize.push_back(dist);
  Randomization speed;
  speed.obstacle = "sudden";
  speed.field = "speed";
  speed.dist = Randomization::Dist::Normal;
  speed.a = 1.3;
  speed.b = 0.2;
  s.randomize.push_back(speed);
  return s;
}

}  // namespace ranav::test
