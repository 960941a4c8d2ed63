#include "pathbench/movable_obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ranav {

Cell MovableObstacle::cell_shift() const {
  return {static_cast<int>(std::floor(offset.x() + 0.5)), static_cast<int>(std::floor(offset.y() + 0.5))};
}

std::vector<Cell> MovableObstacle::occupied(int width, int height) const {
  const Cell s = cell_shift();
  std::vector<Cell> out;
  out.reserve(home.size());
  for (const Cell& c : home) {
    const Cell m{c.x + s.x, c.y + s.y};
    if (m.x >= 0 && m.y >= 0 && m.x < width && m.y < height) out.push_back(m);
  }
  return out;
}

Vec2 MovableObstacle::center() const {
  if (home.empty()) return offset;
  Vec2 lo = unit_cell_center(home.front());
  Vec2 hi = lo;
  for (const Cell& c : home) {
    lo = lo.cwiseMin(unit_cell_center(c));
    hi = hi.cwiseMax(unit_cell_center(c));
  }
  return 0.5 * (lo + hi) + offset;
}

Vec2 MovableObstacle::half_extent() const {
  if (home.empty()) return Vec2::Zero();
  Cell lo = home.front();
  Cell hi = lo;
  for (const Cell& c : home) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  return 0.5 * Vec2(hi.x - lo.x + 1, hi.y - lo.y + 1);
}

double MovableObstacle::distance_to(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Cell& c : home) best = std::min(best, (unit_cell_center(c) + offset - p).norm());
  return best;
}

}  // namespace ranav
