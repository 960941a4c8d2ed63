// A movable high-risk obstacle of the path-search experiment: a block of cells
// that stands still (Type III) until the agent comes within d_safe, then moves
// at a constant velocity (Type II).
//
// Motion is kept exact: the block's offset from its home cells accumulates
// velocity x steps in floating point, so the block is at a fractional position
// (used for distances: the paper's dynamic minimum distances 0.5 and 2.06 are
// not cell-centre distances). The cells it occupies (used for the occupancy
// grid and for collisions) are its home cells shifted by the offset rounded to
// the nearest cell, halves rounded up (floor(offset + 0.5)). Occupied cells
// that leave the map are dropped.
#pragma once
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace ranav {

/// One block-shaped movable obstacle.
struct MovableObstacle {
  std::vector<Cell> home;       // cells at the start, sorted by Cell::operator<
  Vec2 offset = Vec2::Zero();   // exact displacement from home (cells)
  Vec2 velocity = Vec2::Zero(); // cells per step; zero until triggered
  bool moving = false;
  int trigger_step = -1;        // step at which it was triggered, -1 if never

  /// The integer shift of the occupied cells: floor(offset + 0.5) per axis.
  Cell cell_shift() const;
  /// The cells it occupies now, inside a width x height map.
  std::vector<Cell> occupied(int width, int height) const;
  /// Centre of the block at its exact position (cell-centre coordinates).
  Vec2 center() const;
  /// Half side of the block's bounding box (cells).
  Vec2 half_extent() const;
  /// Smallest distance from point p to the exact centre of one of its cells.
  double distance_to(const Vec2& p) const;
};

/// Centre of a cell of a unit grid with origin 0.
inline Vec2 unit_cell_center(const Cell& c) { return Vec2(c.x + 0.5, c.y + 0.5); }

}  // namespace ranav
