// A 2-D scanning LiDAR on the robot: each beam cast from the robot's centre
// as World::ray_cast casts it (all beams of a scan as one fan,
// world/ray_fan.hpp), with real occlusion (a beam stops at the first obstacle;
// SensorSpec::occlusion off also lists what lies behind, Scan::hidden),
// Gaussian range noise and the hit obstacle's ground-truth id and class on
// each beam (as in the paper's simulation).
#pragma once
#include <vector>

#include "common/rng.hpp"
#include "scenario/scenario.hpp"
#include "sensing/scan.hpp"
#include "world/ray_fan.hpp"

namespace ranav {

class World;
struct RayHit;

class Lidar2D {
 public:
  /// `noise` is the trial's "sensor" stream: RandomStream(seed, scenario, trial, "sensor").
  Lidar2D(const SensorSpec& spec, RandomStream noise);

  /// Number of beams: round(fov / resolution), one more when fov < 360 degrees.
  int ray_count() const { return ray_count_; }
  /// Seconds between scans (1 / rate).
  double period() const { return 1.0 / spec_.rate_hz; }
  /// World-frame direction of beam i: -fov/2 + i * resolution.
  double ray_angle(int i) const;

  /// Takes a scan of `world` from the robot's current position at time `t`.
  /// Beams come in ascending angle order.
  Scan scan(const World& world, double t);

 private:
  /// Appends the entry points of the obstacles behind `hit` on the beam
  /// from `origin` along `dir` (the sensor without occlusion).
  void add_hidden(const World& world, const Vec2& origin, const Vec2& dir, RayHit hit,
                  std::vector<Vec2>& out) const;

  SensorSpec spec_;
  RandomStream noise_;
  int ray_count_ = 0;
  // unit(ray_angle(i)) per beam: the beams keep their world-frame directions
  // from scan to scan, so their sines, cosines and sectors are taken once.
  RayFan beams_;
};

}  // namespace ranav
