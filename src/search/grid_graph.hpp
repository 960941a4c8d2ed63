// The 8-connected grid graph that A*, D* Lite, R-A* and the Moving AI benchmark share.
// A cell value is mapped to a connectivity class; a move joins two cells of the
// same class and never cuts a corner: a diagonal step also needs both
// orthogonal neighbours it passes between to be of the source's class. Step
// costs are octile: 1 orthogonal, sqrt(2) diagonal, times the grid resolution.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "common/grid.hpp"

namespace ranav {

/// How a cell value is read.
enum class CellRule {
  Occupancy,  // 0 free, any nonzero value blocked
  Terrain     // kTerrainBlocked blocked; other values are terrain classes that connect only to themselves
};

/// The terrain class that connects to nothing.
constexpr uint8_t kTerrainBlocked = 255;

/// sqrt(2), the octile diagonal step.
constexpr double kSqrt2 = 1.41421356237309504880;

/// One of the 8 moves: the one neighbour table of every search. The order
/// (E, NE, N, NW, W, SW, S, SE) is the order in which searches visit
/// neighbours. It decides D* Lite's choice among equally short successors;
/// A* and R-A* do not depend on it, as their open list orders entries
/// totally by key and cell index (open_list.hpp) and a node's parent is that
/// of the first expansion to reach it with its final g.
struct GridMove {
  int dx;
  int dy;
  bool diagonal;
};
constexpr int kGridMoveCount = 8;
constexpr GridMove kGridMoves[kGridMoveCount] = {{1, 0, false},  {1, 1, true},   {0, 1, false},
                                                 {-1, 1, true},  {-1, 0, false}, {-1, -1, true},
                                                 {0, -1, false}, {1, -1, true}};

/// The row-major index offset of each move on a grid `width` cells wide.
inline void grid_move_offsets(int width, int (&offset)[kGridMoveCount]) {
  for (int k = 0; k < kGridMoveCount; ++k) offset[k] = kGridMoves[k].dy * width + kGridMoves[k].dx;
}

/// A read-only view of a cell grid as an 8-connected graph. The grid must
/// outlive the view.
class GridGraph {
 public:
  /// `corner_cutting`: a diagonal step needs only its target cell to be of
  /// the source's class (released EGO's guide A*), not both cells it passes
  /// between.
  GridGraph(const Grid2D<uint8_t>& grid, CellRule rule, bool corner_cutting = false)
      : grid_(&grid), rule_(rule), corner_cutting_(corner_cutting) {}

  int width() const { return grid_->width(); }
  int height() const { return grid_->height(); }
  double resolution() const { return grid_->resolution(); }
  const Grid2D<uint8_t>& grid() const { return *grid_; }
  CellRule rule() const { return rule_; }

  /// The connectivity class of cell (x, y), which must be in bounds.
  uint8_t cell_class(int x, int y) const {
    const uint8_t v = (*grid_)(x, y);
    return rule_ == CellRule::Occupancy ? (v != 0 ? kTerrainBlocked : 0) : v;
  }
  /// True when c is in bounds and not blocked.
  bool passable(const Cell& c) const {
    return grid_->in_bounds(c) && cell_class(c.x, c.y) != kTerrainBlocked;
  }
  /// True when move k (index into kGridMoves) from (x, y) is allowed.
  bool can_move(int x, int y, int k) const {
    const GridMove& m = kGridMoves[k];
    const int nx = x + m.dx;
    const int ny = y + m.dy;
    if (!grid_->in_bounds(nx, ny)) return false;
    const uint8_t c = cell_class(x, y);
    if (c == kTerrainBlocked || cell_class(nx, ny) != c) return false;
    // No corner cutting: a diagonal passes between (nx, y) and (x, ny).
    return !m.diagonal || corner_cutting_ || (cell_class(nx, y) == c && cell_class(x, ny) == c);
  }
  /// Cost of move k, in grid units (cells times resolution).
  double step_cost(int k) const { return kGridMoves[k].diagonal ? diagonal_cost() : resolution(); }
  double diagonal_cost() const { return kSqrt2 * resolution(); }

 private:
  const Grid2D<uint8_t>* grid_;
  CellRule rule_;
  bool corner_cutting_ = false;
};

/// Length of a cell path in grid units, or +infinity when a step is not an
/// allowed move (so a test or a checker can validate any planner's path).
inline double grid_path_cost(const GridGraph& g, const std::vector<Cell>& cells) {
  const double inf = std::numeric_limits<double>::infinity();
  if (cells.empty()) return inf;
  if (!g.passable(cells.front())) return inf;
  double cost = 0.0;
  for (size_t i = 1; i < cells.size(); ++i) {
    const int dx = cells[i].x - cells[i - 1].x;
    const int dy = cells[i].y - cells[i - 1].y;
    int k = -1;
    for (int j = 0; j < kGridMoveCount; ++j)
      if (kGridMoves[j].dx == dx && kGridMoves[j].dy == dy) k = j;
    if (k < 0 || !g.can_move(cells[i - 1].x, cells[i - 1].y, k)) return inf;
    cost += g.step_cost(k);
  }
  return cost;
}

}  // namespace ranav
