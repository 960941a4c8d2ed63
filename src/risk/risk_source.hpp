// One obstacle as the risk model sees it: where it is, how big and how turned,
// how it moves, what it is and which of the paper's types it belongs to.
#pragma once
#include <cstring>

#include "common/geometry.hpp"
#include "common/semantic_types.hpp"

namespace ranav {

/// The description of one risk source (an obstacle) in world coordinates.
struct RiskSource {
  Vec2 position = Vec2::Zero();                // centre mu (m)
  Vec2 half_extent = Vec2(0.5, 0.5);           // half size along the obstacle's own x and y (m)
  double yaw = 0.0;                            // rotation of the obstacle's x axis from world +x (rad)
  Vec2 velocity = Vec2::Zero();                // m/s; used by Type II only
  SemanticClass cls = SemanticClass::Unknown;  // semantic class (weight k per class)
  ObstacleType type = ObstacleType::I_Static;  // paper's type (model and weight per type)
  double weight = 1.0;                         // multiplies the class and type weight k (occlusion corners)
};

/// True when a and b hold the same bits in every field, so that every risk
/// value computed from one is the value computed from the other (== would
/// call -0.0 and +0.0 equal, whose products can differ in sign).
inline bool same_bits(const RiskSource& a, const RiskSource& b) {
  const auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return same(a.position, b.position) && same(a.half_extent, b.half_extent) && same(a.yaw, b.yaw) &&
         same(a.velocity, b.velocity) && a.cls == b.cls && a.type == b.type && same(a.weight, b.weight);
}

}  // namespace ranav
