#include "pathbench/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace ranav {

double path_length(const std::vector<Cell>& cells) {
  double len = 0.0;
  for (size_t i = 1; i < cells.size(); ++i) {
    const int dx = std::abs(cells[i].x - cells[i - 1].x);
    const int dy = std::abs(cells[i].y - cells[i - 1].y);
    if (dx + dy == 1)
      len += 1.0;
    else if (dx == 1 && dy == 1)
      len += 1.41421356237309504880;
    else
      len += std::sqrt(static_cast<double>(dx * dx + dy * dy));
  }
  return len;
}

double min_distance(const Cell& cell, const std::vector<MovableObstacle>& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  const Vec2 p = unit_cell_center(cell);
  for (const MovableObstacle& o : obstacles) best = std::min(best, o.distance_to(p));
  return best;
}

double min_distance(const std::vector<Cell>& cells, const std::vector<MovableObstacle>& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  for (const Cell& c : cells) best = std::min(best, min_distance(c, obstacles));
  return best;
}

}  // namespace ranav
