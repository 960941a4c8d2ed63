// The dynamic environment: the trigger fires exactly at d_safe, the block
// moves exactly as documented, collisions and distances are counted right.
#include <catch2/catch.hpp>
#include <cmath>

#include "pathbench/baseline_step_planners.hpp"
#include "pathbench/dynamic_episode.hpp"
#include "pathbench/path_metrics.hpp"

using namespace ranav;

namespace {

PathMap open_map(int w, int h, Cell start, Cell goal) {
  PathMap m;
  m.static_cells = Grid2D<uint8_t>(w, h, 1.0, Vec2::Zero(), 0);
  m.start = start;
  m.goal = goal;
  return m;
}

MovableObstacle block(int x0, int y0, int size) {
  MovableObstacle o;
  for (int y = y0; y < y0 + size; ++y)
    for (int x = x0; x < x0 + size; ++x) o.home.push_back({x, y});
  return o;
}

}  // namespace

TEST_CASE("a block starts moving exactly when the agent first comes within d_safe") {
  // Agent walks the row y = 5 from x = 0 to x = 19; the block covers x 10-11, y 7-8.
  PathMap m = open_map(20, 10, {0, 5}, {19, 5});
  m.movable.push_back(block(10, 7, 2));
  // At x = 8 the nearest block cell centre is (2, 2) away: 2.83; at x = 9 it is (1, 2): 2.24.
  for (const auto& [d_safe, expected] : std::vector<std::pair<double, int>>{{2.9, 8}, {2.8, 9}, {2.2, 10}}) {
    PathBenchParams p;
    p.d_safe = d_safe;
    AStarStepPlanner astar;
    const EpisodeResult r = run_dynamic(m, p, astar);
    INFO("d_safe " << d_safe);
    REQUIRE(r.cells.size() > 10);
    CHECK(r.cells[8] == Cell{8, 5});  // the straight line is the unique shortest path up to here
    int first_within = -1;
    for (size_t i = 0; i < r.cells.size() && first_within < 0; ++i)
      if (min_distance(r.cells[i], m.movable) <= d_safe) first_within = static_cast<int>(i);
    CHECK(first_within == expected);
    CHECK(r.first_trigger_step == expected);
    REQUIRE(r.final_movable.size() == 1);
    const MovableObstacle& o = r.final_movable[0];
    CHECK(o.moving);
    CHECK(o.trigger_step == expected);
    // Triggered after move k = trigger_step - 1 and advanced that step and every later one.
    const int advances = r.steps - expected + 1;
    CHECK(o.offset.x() == Approx(p.velocity_x * advances).margin(1e-12));
    CHECK(o.offset.y() == Approx(p.velocity_y * advances).margin(1e-12));
  }
}

TEST_CASE("a block out of reach of the agent never moves") {
  PathMap m = open_map(20, 10, {0, 1}, {19, 1});
  m.movable.push_back(block(10, 7, 2));
  PathBenchParams p;
  p.d_safe = 4.0;  // the nearest approach is 5.1
  AStarStepPlanner astar;
  const EpisodeResult r = run_dynamic(m, p, astar);
  CHECK(r.reached);
  CHECK(r.first_trigger_step == -1);
  CHECK_FALSE(r.final_movable[0].moving);
  CHECK(r.final_movable[0].offset == Vec2::Zero());
  CHECK(r.length == Approx(19.0));
  CHECK(r.min_dist == Approx(std::hypot(0.0, 6.0)));  // (10, 1) to (10, 7)
}

TEST_CASE("a block moving onto the agent's cell is a collision at distance 0") {
  // A corridor y = 1 between walls; the block stands in a gap of the upper wall
  // at (3, 2) and drops one cell per step from the start (d_safe large).
  PathMap m = open_map(8, 3, {2, 1}, {7, 1});
  for (int x = 0; x < 8; ++x) {
    m.static_cells(x, 0) = 1;
    if (x != 3) m.static_cells(x, 2) = 1;
  }
  m.movable.push_back(block(3, 2, 1));
  PathBenchParams p;
  p.d_safe = 100.0;
  p.velocity_x = 0.0;
  p.velocity_y = -1.0;
  AStarStepPlanner astar;
  const EpisodeResult r = run_dynamic(m, p, astar);
  // Step 0: the agent moves to (3, 1), then the block drops onto it.
  CHECK(r.first_trigger_step == 0);
  CHECK(r.cells[1] == Cell{3, 1});
  CHECK(r.collision_steps >= 1);
  CHECK(r.collided());
  CHECK(r.min_dist == 0.0);
  CHECK(r.reached);
}

TEST_CASE("path length and minimum distance on a hand-made path") {
  const std::vector<Cell> path{{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 2}};
  CHECK(path_length(path) == Approx(2 * std::sqrt(2.0) + 2));
  CHECK(path_length({{0, 0}}) == 0.0);
  MovableObstacle o = block(3, 3, 2);  // cells (3..4, 3..4)
  CHECK(min_distance(path, {o}) == Approx(1.0));  // (4, 2) below (4, 3)
  o.offset = Vec2(0.0, 0.5);
  CHECK(min_distance(path, {o}) == Approx(1.5));
  o.offset = Vec2(-0.5, -0.3);
  CHECK(o.cell_shift() == Cell{0, 0});  // floor(-0.5 + 0.5) = 0, floor(-0.3 + 0.5) = 0
  CHECK(min_distance(path, {o}) == Approx(std::hypot(0.5, 0.7)));
  o.offset = Vec2(-1.0, -0.6);
  CHECK(o.cell_shift() == Cell{-1, -1});
  CHECK(min_distance(std::vector<Cell>{}, {o}) == std::numeric_limits<double>::infinity());
}

TEST_CASE("static run: A* length and distance to a block on a hand-made map") {
  // 7 x 3, start (0, 1), goal (6, 1), a 1-cell block at (3, 2): the unique
  // shortest path is the row y = 1 (length 6), passing the block at distance 1.
  PathMap m = open_map(7, 3, {0, 1}, {6, 1});
  m.movable.push_back(block(3, 2, 1));
  AStarStepPlanner astar;
  const EpisodeResult r = run_static(m, astar);
  REQUIRE(r.reached);
  std::vector<Cell> row;
  for (int x = 0; x <= 6; ++x) row.push_back({x, 1});
  CHECK(r.cells == row);
  CHECK(r.length == Approx(6.0));
  CHECK(r.min_dist == Approx(1.0));
  CHECK(r.collision_steps == 0);
  // The same map in the dynamic environment with the block never triggered: same numbers.
  PathBenchParams p;
  p.d_safe = 0.5;
  const EpisodeResult d = run_dynamic(m, p, astar);
  CHECK(d.reached);
  CHECK(d.cells == row);
  CHECK(d.steps == 6);
  CHECK(d.length == Approx(6.0));
  CHECK(d.min_dist == Approx(1.0));
}
