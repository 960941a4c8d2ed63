// Test helper: analytic 2-D LiDAR over circles and oriented boxes moving at
// constant velocity, with occlusion (each ray ends at its nearest hit) and
// optional Gaussian range noise. Follows SensorSpec's ray layout.
#pragma once
#include <vector>

#include "common/rng.hpp"
#include "perception/perception_measure.hpp"
#include "scenario/scenario.hpp"
#include "sensing/scan.hpp"

namespace ranav::test {

struct SynthObject {
  int id = 0;
  SemanticClass cls = SemanticClass::Person;
  bool box = false;
  Vec2 p0 = Vec2::Zero();  // position at t = 0
  Vec2 v = Vec2::Zero();   // velocity once started
  double t_start = 0.0;    // starts moving at this time
  double radius = 0.3;     // circle
  Vec2 half = Vec2(0.5, 0.5);  // box
  double yaw = 0.0;            // box
  Vec2 position(double t) const { return p0 + v * std::max(0.0, t - t_start); }
  bool moving(double t) const { return t > t_start && v.norm() > 0; }
};

/// A person (circle of radius r) at p walking at v.
SynthObject person(int id, Vec2 p, Vec2 v = Vec2::Zero(), double r = 0.3);
/// A building (axis-aligned unless yaw) centred at c with half sizes h.
SynthObject building(int id, Vec2 c, Vec2 h, double yaw = 0.0);

/// The scan at time t from `origin`; `noise` adds range noise of sensor.range_noise.
Scan make_scan(const std::vector<SynthObject>& objects, const Vec2& origin, double t,
               const SensorSpec& sensor, RandomStream* noise = nullptr);

/// The true object states at time t.
std::vector<TruthObject> truth_at(const std::vector<SynthObject>& objects, double t);

}  // namespace ranav::test
