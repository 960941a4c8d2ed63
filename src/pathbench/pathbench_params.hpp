// Every choice of the path-search experiment of Section V-A (Table "Path search
// result comparison"), with its default in one place. The paper gives only the
// map size (50 x 50, dimensionless), the obstacle velocity (-0.5, -0.3) and the
// existence of a trigger distance d_safe; every other value here is ours.
//
// Units: one cell is one unit of length; one simulation step is one unit of
// time, so velocities are cells per step.
#pragma once
#include <string>

#include "common/params.hpp"

namespace ranav {

/// The random maps, the movable high-risk obstacles and the dynamic episode.
struct PathBenchParams {
  // Map.
  int width = 50;         // cells
  int height = 50;        // cells
  double density = 0.2;   // fraction of all cells that are static (Type I) obstacle cells
  // Start and goal: start uniform in the square [corner_margin, corner_margin +
  // corner_size - 1]^2 (lower-left), goal uniform in the mirrored square at the
  // upper-right corner; cells within Chebyshev distance clear_radius of either
  // are kept free of static obstacles.
  int corner_margin = 2;
  int corner_size = 6;
  int clear_radius = 1;
  // Movable high-risk (Type III) obstacles: movable_min..movable_max square
  // blocks of block_size cells. Block k is centred at start + t (goal - start)
  // + s n, n the unit normal of the start-goal line, t uniform in
  // [corridor_t_lo, corridor_t_hi], s uniform in [-corridor_offset,
  // corridor_offset]; a draw whose block comes within block_gap cells
  // (Chebyshev) of another block, or within clear_radius of start or goal, is
  // redrawn (up to placement_attempts times, then the block is dropped).
  int movable_min = 1;
  int movable_max = 3;
  int block_size = 2;
  double corridor_t_lo = 0.3;
  double corridor_t_hi = 0.7;
  double corridor_offset = 3.0;
  int block_gap = 2;
  int placement_attempts = 50;
  std::string movable_class = "person";  // semantic class of the movable blocks (risk weight)
  std::string static_class = "building";  // semantic class of the static cells
  // A map whose goal is unreachable from its start (8-connected, no corner
  // cutting, movable blocks counted as obstacles) is redrawn with the next
  // attempt number, up to map_attempts times.
  int map_attempts = 100;
  // Dynamic episode.
  double d_safe = 4.0;       // trigger: a block starts moving when the agent's cell centre is within this of one of its cell centres
  double velocity_x = -0.5;  // cells per step, once triggered
  double velocity_y = -0.3;
  int step_cap = 400;        // steps before an episode is cut off (counted as not reached)

  void describe(ParamTable& t);
  /// Throws InputError when the values cannot make a map.
  void validate() const;
};

}  // namespace ranav
