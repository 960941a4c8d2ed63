// The beams of a 2-D LiDAR: ray directions cast together from one origin,
// each with the angular sector it points into. World::cast_fan sorts the
// obstacles near the origin into these sectors once per scan, so that each
// ray is tested only against the fixtures of its sector instead of walking
// Box2D's tree once per ray (a fifth of a closed-loop trial's time before).
#pragma once
#include <cstddef>
#include <vector>

#include "common/geometry.hpp"

namespace ranav {

class RayFan {
 public:
  /// Sectors of the full turn (a fixture is listed in every sector its
  /// bounding circle reaches, plus one on each side).
  static constexpr int kSectors = 256;

  RayFan() = default;
  /// `directions` are unit vectors; their sectors are computed here, once.
  explicit RayFan(std::vector<Vec2> directions);

  size_t size() const { return directions_.size(); }
  const Vec2& direction(size_t i) const { return directions_[i]; }
  int sector(size_t i) const { return sectors_[i]; }

  /// The sector of the direction at angle `angle` (rad, any value).
  static int sector_of(double angle);

 private:
  std::vector<Vec2> directions_;
  std::vector<int> sectors_;
};

}  // namespace ranav
