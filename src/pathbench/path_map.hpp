// One random map of the path-search experiment and its generator.
//
// Map i of a run with master seed S is drawn from RandomStream(S, "pathbench",
// i, purpose) with the purposes "start-goal#a", "movable#a" and "static#a" for
// attempt a = 0, 1, ...: it depends on (S, i, the parameters) only, never on a
// planner. Drawing order: start and goal, then the movable blocks near the
// straight start-goal corridor (rule in PathBenchParams), then exactly
// round(density x width x height) static cells chosen uniformly among the cells
// that are neither near start/goal nor in a block. A map whose goal cannot be
// reached from its start (8-connected, no corner cutting, blocks blocked) is
// redrawn with the next attempt.
#pragma once
#include <cstdint>
#include <vector>

#include "common/grid.hpp"
#include "pathbench/movable_obstacle.hpp"
#include "pathbench/pathbench_params.hpp"

namespace ranav {

/// Static cells, movable blocks, start and goal of one map.
struct PathMap {
  Grid2D<uint8_t> static_cells;          // 1 = static (Type I) obstacle cell, 0 = free
  std::vector<MovableObstacle> movable;  // at their home positions, not moving
  Cell start;
  Cell goal;
  int attempt = 0;                       // which attempt produced the map
};

/// Generates map `index` of the run seeded `seed`. Throws InputError when
/// map_attempts draws all fail.
PathMap generate_path_map(const PathBenchParams& params, uint64_t seed, uint64_t index);

/// The occupancy a planner sees: static cells plus the cells every block
/// occupies now (value 1), 0 elsewhere.
Grid2D<uint8_t> occupancy_of(const PathMap& map, const std::vector<MovableObstacle>& movable);

/// True when goal is reachable from start on `occ` (8-connected, no corner cutting).
bool reachable(const Grid2D<uint8_t>& occ, Cell start, Cell goal);

}  // namespace ranav
