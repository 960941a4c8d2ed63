// The two numbers of the paper's path-search table, for any cell path.
#pragma once
#include <vector>

#include "common/grid.hpp"
#include "pathbench/movable_obstacle.hpp"

namespace ranav {

/// Length of a cell path: 1 per orthogonal step, sqrt(2) per diagonal step,
/// the exact Euclidean length for any other step; 0 for fewer than two cells.
double path_length(const std::vector<Cell>& cells);

/// Smallest centre-to-centre distance between a cell of the path and a cell of
/// one of the obstacles at its exact (possibly fractional) position; +infinity
/// when either list is empty. A path next to a block scores 1, a diagonal
/// neighbour sqrt(2), a path through it 0 (the paper's A*: 1, R-A*: 2.83 = 2 sqrt 2).
double min_distance(const std::vector<Cell>& cells, const std::vector<MovableObstacle>& obstacles);

/// Smallest distance from one cell centre to the obstacles (+infinity when none).
double min_distance(const Cell& cell, const std::vector<MovableObstacle>& obstacles);

}  // namespace ranav
