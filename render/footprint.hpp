// The outline of an obstacle's footprint as a polygon, for drawing (top-down
// fill and 3-D extrusion).
#pragma once
#include <vector>

#include "common/geometry.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// The footprint of `shape` moved by `offset`, counter-clockwise; a circle
/// becomes a regular polygon of `circle_segments` vertices.
std::vector<Vec2> footprint(const Shape& shape, const Vec2& offset, int circle_segments = 32);

}  // namespace ranav
