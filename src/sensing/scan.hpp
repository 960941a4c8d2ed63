// What the sensors report, as a planner receives it: a 2-D scan of ranges
// with the hit object's id and semantic class (ground-truth labels, as in the
// paper's simulation) and, when asked for, a 3-D scan taken at the same time.
// Data only: the sensors that take them (lidar2d.hpp, lidar3d.hpp) read the
// world, and nothing here does.
#pragma once
#include <memory>
#include <vector>

#include "common/geometry.hpp"
#include "common/semantic_types.hpp"

namespace ranav {

/// One ray of a 3-D scan.
struct LidarReturn {
  Vec3 point = Vec3::Zero();  // world frame (z above the ground); the ray's far end when !hit
  bool hit = false;
  bool ground = false;        // the return is from the ground plane
  int obstacle = -1;          // index into Scenario::obstacles, -1 for ground or no return
  SemanticClass cls = SemanticClass::Unknown;  // the obstacle's class (Unknown for ground)
  double range = 0.0;         // measured 3-D range (m); range_max when !hit
};

/// A whole 3-D scan taken at time `t` from `origin`.
struct Scan3D {
  double t = 0.0;
  Vec3 origin = Vec3::Zero();
  /// Azimuth-major: ray (a, c) at index a * channels + c.
  std::vector<LidarReturn> rays;
};

/// One ray of a scan.
struct ScanRay {
  double angle = 0.0;  // world-frame direction (rad)
  double range = 0.0;  // measured range (m, noise included); equals max range when !hit
  bool hit = false;
  Vec2 point = Vec2::Zero();  // world-frame end point (hit point, or the end of the ray)
  int object_id = -1;         // index into Scenario::obstacles, -1 when nothing was hit
  SemanticClass cls = SemanticClass::Unknown;
};

/// A whole scan taken at time `t` from `origin`.
struct Scan {
  double t = 0.0;
  Vec2 origin = Vec2::Zero();
  double range_max = 0.0;
  std::vector<ScanRay> rays;
  /// With SensorSpec::occlusion off, the entry point of every obstacle a
  /// beam crosses behind its first hit (beam by beam, near to far); empty
  /// otherwise. Only the local occupancy map reads them: the released EGO
  /// simulator's cloud is a map, not beams a tracker could follow.
  std::vector<Vec2> hidden;
  /// A 3-D scan taken at the same time, for a planner that asked for one
  /// (Planner::cloud_period_s); null otherwise.
  std::shared_ptr<const Scan3D> cloud;
};

}  // namespace ranav
