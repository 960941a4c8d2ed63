// Scenario builders for tests: concrete scenarios written in C++, so the
// world, sensing and trial tests do not depend on the JSON parser.
#pragma once
#include <string>

#include "common/geometry.hpp"
#include "scenario/scenario.hpp"

namespace ranav::test {

/// An empty 100 m x 100 m world, robot at (0, 0), goal at (20, 0).
inline Scenario empty_scenario(const std::string& name = "test") {
  Scenario s;
  s.name = name;
  s.bounds_min = Vec2(-50, -50);
  s.bounds_max = Vec2(50, 50);
  s.step_s = 0.01;
  s.robot.start = Vec2(0, 0);
  s.robot.goal = Vec2(20, 0);
  s.robot.radius = 0.2;
  s.robot.v_max = 2.0;
  s.robot.a_max = 3.0;
  s.trials.timeout_s = 60.0;
  s.trials.goal_tolerance = 0.3;
  return s;
}

inline Obstacle circle(const std::string& id, SemanticClass cls, Vec2 c, double r) {
  Obstacle o;
  o.id = id;
  o.cls = cls;
  o.shape.kind = Shape::Kind::Circle;
  o.shape.center = c;
  o.shape.radius = r;
  o.height = cls == SemanticClass::Person ? 1.7 : 3.0;
  return o;
}

inline Obstacle box(const std::string& id, SemanticClass cls, Vec2 c, Vec2 half, double yaw = 0.0) {
  Obstacle o;
  o.id = id;
  o.cls = cls;
  o.shape.kind = Shape::Kind::Box;
  o.shape.center = c;
  o.shape.half_extent = half;
  o.shape.yaw = yaw;
  o.height = 10.0;
  return o;
}

inline Obstacle polygon(const std::string& id, SemanticClass cls, std::vector<Vec2> vertices) {
  Obstacle o;
  o.id = id;
  o.cls = cls;
  o.shape.kind = Shape::Kind::Polygon;
  Vec2 c = Vec2::Zero();
  for (const Vec2& v : vertices) c += v;
  o.shape.center = c / static_cast<double>(vertices.size());
  o.shape.vertices = std::move(vertices);
  o.height = 5.0;
  return o;
}

/// A person standing at `c` until `trigger` fires, then walking `heading` at `speed`.
inline Obstacle sudden_person(const std::string& id, Vec2 c, Trigger trigger, double heading, double speed,
                              double start_delay = 0.0) {
  Obstacle o = circle(id, SemanticClass::Person, c, 0.3);
  o.behaviour.kind = Behaviour::Kind::SuddenStart;
  o.behaviour.triggers.push_back(trigger);
  o.behaviour.motion.heading = heading;
  o.behaviour.motion.speed = speed;
  o.behaviour.motion.start_delay = start_delay;
  return o;
}

inline Trigger distance_trigger(double d) {
  Trigger t;
  t.kind = Trigger::Kind::Distance;
  t.distance = d;
  return t;
}

inline Trigger time_trigger(double time) {
  Trigger t;
  t.kind = Trigger::Kind::Time;
  t.time = time;
  return t;
}

inline Trigger sight_trigger(double max_range) {
  Trigger t;
  t.kind = Trigger::Kind::LineOfSight;
  t.max_range = max_range;
  return t;
}

}  // namespace ranav::test
