// The map generator: deterministic, exact density, start/goal/blocks where the
// documented rule puts them, always solvable.
#include <catch2/catch.hpp>
#include <cmath>

#include "pathbench/path_map.hpp"

using namespace ranav;

namespace {
size_t count_static(const PathMap& m) {
  size_t n = 0;
  for (uint8_t v : m.static_cells.data()) n += v != 0;
  return n;
}
bool same(const PathMap& a, const PathMap& b) {
  if (a.static_cells.data() != b.static_cells.data() || a.start != b.start || a.goal != b.goal ||
      a.movable.size() != b.movable.size() || a.attempt != b.attempt)
    return false;
  for (size_t i = 0; i < a.movable.size(); ++i)
    if (a.movable[i].home != b.movable[i].home) return false;
  return true;
}
}  // namespace

TEST_CASE("the same seed and map index give the same map, another index another map") {
  PathBenchParams p;
  for (uint64_t i = 0; i < 5; ++i) {
    const PathMap a = generate_path_map(p, 7, i);
    const PathMap b = generate_path_map(p, 7, i);
    CHECK(same(a, b));
    CHECK_FALSE(same(a, generate_path_map(p, 7, i + 1)));
    CHECK_FALSE(same(a, generate_path_map(p, 8, i)));
  }
}

TEST_CASE("the generator puts exactly round(density x cells) static cells, and respects start, goal and blocks") {
  for (double density : {0.0, 0.1, 0.2, 0.3}) {
    PathBenchParams p;
    p.density = density;
    for (uint64_t i = 0; i < 20; ++i) {
      const PathMap m = generate_path_map(p, 3, i);
      INFO("density " << density << " map " << i);
      CHECK(count_static(m) == static_cast<size_t>(std::llround(density * p.width * p.height)));
      // Start in the lower-left square, goal in the upper-right one.
      CHECK(m.start.x >= p.corner_margin);
      CHECK(m.start.x < p.corner_margin + p.corner_size);
      CHECK(m.start.y >= p.corner_margin);
      CHECK(m.start.y < p.corner_margin + p.corner_size);
      CHECK(m.goal.x <= p.width - 1 - p.corner_margin);
      CHECK(m.goal.x > p.width - 1 - p.corner_margin - p.corner_size);
      CHECK(m.goal.y > p.height - 1 - p.corner_margin - p.corner_size);
      // Start and goal neighbourhoods free.
      for (int dy = -p.clear_radius; dy <= p.clear_radius; ++dy)
        for (int dx = -p.clear_radius; dx <= p.clear_radius; ++dx) {
          const Cell s{m.start.x + dx, m.start.y + dy}, g{m.goal.x + dx, m.goal.y + dy};
          if (m.static_cells.in_bounds(s)) CHECK(m.static_cells[s] == 0);
          if (m.static_cells.in_bounds(g)) CHECK(m.static_cells[g] == 0);
        }
      // Blocks: count in range, size, on free cells, near the start-goal corridor.
      CHECK(static_cast<int>(m.movable.size()) <= p.movable_max);
      const Vec2 s = unit_cell_center(m.start), g = unit_cell_center(m.goal);
      const Vec2 dir = (g - s).normalized();
      for (const MovableObstacle& o : m.movable) {
        CHECK(o.home.size() == static_cast<size_t>(p.block_size * p.block_size));
        for (const Cell& c : o.home) CHECK(m.static_cells[c] == 0);
        const Vec2 rel = o.center() - s;
        const double along = rel.dot(dir) / (g - s).norm();
        const double across = std::fabs(rel.x() * dir.y() - rel.y() * dir.x());
        CHECK(along >= p.corridor_t_lo - 0.05);
        CHECK(along <= p.corridor_t_hi + 0.05);
        CHECK(across <= p.corridor_offset + 0.75);  // rounding the block to cells moves it by at most 0.5 per axis
      }
      CHECK(reachable(occupancy_of(m, m.movable), m.start, m.goal));
    }
  }
}

TEST_CASE("an impossible density is bad input, not a hang") {
  PathBenchParams p;
  p.density = 0.6;
  p.map_attempts = 3;
  CHECK_THROWS_AS(generate_path_map(p, 1, 0), InputError);
}
