// Small scenes for the local planners' closed-loop tests, built in code.
#pragma once
#include <string>

#include "scenario/scenario.hpp"

namespace ranav::test {

/// Open ground from (0, 0) to (20, 0), no obstacles, 10 m 360 deg LiDAR.
inline Scenario open_ground(const std::string& name) {
  Scenario s;
  s.name = name;
  s.bounds_min = Vec2(-5, -12);
  s.bounds_max = Vec2(25, 12);
  s.robot.start = Vec2(0, 0);
  s.robot.goal = Vec2(20, 0);
  s.sensor.range = 10.0;
  s.sensor.resolution_deg = 0.5;
  s.trials.count = 1;
  s.trials.timeout_s = 40.0;
  return s;
}

inline Obstacle box(const std::string& id, SemanticClass cls, Vec2 center, Vec2 size) {
  Obstacle o;
  o.id = id;
  o.cls = cls;
  o.shape.kind = Shape::Kind::Box;
  o.shape.center = center;
  o.shape.half_extent = size / 2.0;
  o.height = 3.0;
  return o;
}

inline Obstacle disc(const std::string& id, SemanticClass cls, Vec2 center, double radius) {
  Obstacle o;
  o.id = id;
  o.cls = cls;
  o.shape.kind = Shape::Kind::Circle;
  o.shape.center = center;
  o.shape.radius = radius;
  o.height = 1.8;
  return o;
}

/// A 6 m wall across the start-goal line.
inline Scenario wall_scene() {
  Scenario s = open_ground("unit_wall");
  s.obstacles.push_back(box("wall", SemanticClass::Wall, Vec2(10, 0), Vec2(0.4, 6.0)));
  return s;
}

/// Two walls leaving a 2 m gap centred 1.5 m beside the line.
inline Scenario gap_scene() {
  Scenario s = open_ground("unit_gap");
  s.obstacles.push_back(box("wall_north", SemanticClass::Wall, Vec2(10, 6.25), Vec2(0.4, 7.5)));
  s.obstacles.push_back(box("wall_south", SemanticClass::Wall, Vec2(10, -4.25), Vec2(0.4, 9.5)));
  return s;
}

/// One standing object of radius 0.3 m, 0.2 m beside the line.
inline Scenario single_object_scene(const std::string& name, SemanticClass cls) {
  Scenario s = open_ground(name);
  s.obstacles.push_back(disc("object", cls, Vec2(10, 0.2), 0.3));
  return s;
}

/// A 2 x 2 m building across the line, for the clearance of dist0.
inline Scenario block_scene() {
  Scenario s = open_ground("unit_block");
  s.obstacles.push_back(box("block", SemanticClass::Building, Vec2(10, 0.3), Vec2(2.0, 2.0)));
  return s;
}

/// The goal inside a 6 x 6 m building.
inline Scenario goal_in_building_scene() {
  Scenario s = open_ground("unit_goal_in_building");
  s.obstacles.push_back(box("house", SemanticClass::Building, Vec2(20, 0), Vec2(6.0, 6.0)));
  return s;
}

}  // namespace ranav::test
