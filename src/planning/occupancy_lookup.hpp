// How the local planners read an inflated occupancy grid: a nonzero cell is
// blocked, and a point outside the grid is free (EGO-Planner treats unknown
// space as free).
#pragma once
#include <cstdint>

#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace ranav {

/// The inflated occupancy grid a local planner plans on (nonzero = blocked).
using OccupancyGrid = Grid2D<uint8_t>;

/// True when the cell containing p is in the grid and blocked.
inline bool is_blocked(const OccupancyGrid& grid, const Vec2& p) {
  const Cell c = grid.world_to_cell(p);
  return grid.in_bounds(c) && grid[c] != 0;
}

}  // namespace ranav
