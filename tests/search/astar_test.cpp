#include "search/astar.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/brute_force_dijkstra.hpp"

using namespace ranav;
using ranav_test::RefGrid;
using ranav_test::TestRng;

namespace {

RefGrid to_ref(const Grid2D<uint8_t>& g, bool terrain) {
  return RefGrid{g.width(), g.height(), g.data(), terrain};
}

// A random grid: occupancy (density = blocked share) or terrain (classes 0, 1 and blocked).
Grid2D<uint8_t> random_grid(TestRng& rng, int w, int h, double density, bool terrain) {
  Grid2D<uint8_t> g(w, h);
  for (size_t i = 0; i < g.size(); ++i) {
    if (rng.uniform() < density) {
      g.at_index(i) = terrain ? kTerrainBlocked : static_cast<uint8_t>(1 + rng.below(255));
    } else {
      g.at_index(i) = terrain && rng.uniform() < 0.3 ? 1 : 0;
    }
  }
  return g;
}

}  // namespace

TEST_CASE("A* cost equals a brute-force Dijkstra on random grids", "[astar]") {
  TestRng rng(20261214);
  AStarSearch search;  // one object for all grids: buffer reuse across sizes is part of the test
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const bool terrain = trial % 3 == 2;
    const int w = 1 + rng.below(40);
    const int h = 1 + rng.below(40);
    const double density = 0.05 * rng.below(10);  // 0 .. 45 %
    const Grid2D<uint8_t> grid = random_grid(rng, w, h, density, terrain);
    const RefGrid ref = to_ref(grid, terrain);
    const CellRule rule = terrain ? CellRule::Terrain : CellRule::Occupancy;
    for (int q = 0; q < 4; ++q) {
      const Cell s{rng.below(w), rng.below(h)};
      const Cell t{rng.below(w), rng.below(h)};
      const double expected = ranav_test::reference_dijkstra(ref, s.x, s.y)[grid.index(t)];
      const GridPath p = search.search(grid, s, t, rule);
      INFO("trial " << trial << " " << w << "x" << h << " density " << density << " terrain " << terrain
                    << " start " << s.x << "," << s.y << " goal " << t.x << "," << t.y);
      if (std::isinf(expected)) {
        ++unreachable;
        CHECK(p.status == SearchStatus::NoPath);
        CHECK(p.cells.empty());
      } else {
        ++found;
        REQUIRE(p.status == SearchStatus::Found);
        CHECK(p.cost == Approx(expected).margin(1e-9));
        CHECK(p.cells.front() == s);
        CHECK(p.cells.back() == t);
        CHECK(grid_path_cost(GridGraph(grid, rule), p.cells) == Approx(p.cost).margin(1e-9));
      }
    }
  }
  CHECK(found > 300);
  CHECK(unreachable > 100);
}

TEST_CASE("A* costs scale with the grid resolution", "[astar]") {
  TestRng rng(7);
  Grid2D<uint8_t> grid = random_grid(rng, 30, 20, 0.2, false);
  Grid2D<uint8_t> metric(30, 20, 0.1);
  metric.data() = grid.data();
  grid(0, 0) = metric(0, 0) = 0;
  grid(29, 19) = metric(29, 19) = 0;
  const GridPath a = astar_search(grid, {0, 0}, {29, 19});
  const GridPath b = astar_search(metric, {0, 0}, {29, 19});
  REQUIRE(a.status == b.status);
  if (a.status == SearchStatus::Found) CHECK(b.cost == Approx(0.1 * a.cost).epsilon(1e-12));
}

TEST_CASE("A* never cuts a corner", "[astar]") {
  Grid2D<uint8_t> g(2, 2);
  SECTION("one orthogonal neighbour blocked: go around") {
    g(1, 0) = 1;
    const GridPath p = astar_search(g, {0, 0}, {1, 1});
    REQUIRE(p.status == SearchStatus::Found);
    CHECK(p.cost == Approx(2.0));
    CHECK(p.cells == std::vector<Cell>{{0, 0}, {0, 1}, {1, 1}});
  }
  SECTION("both blocked: the diagonal alone does not connect") {
    g(1, 0) = 1;
    g(0, 1) = 1;
    CHECK(astar_search(g, {0, 0}, {1, 1}).status == SearchStatus::NoPath);
  }
  SECTION("terrain: a diagonal between two other-class cells is not allowed") {
    g(1, 0) = 1;  // water beside a ground diagonal
    CHECK(astar_search(g, {0, 0}, {1, 1}, CellRule::Terrain).cost == Approx(2.0));
    g(0, 1) = 1;
    CHECK(astar_search(g, {0, 0}, {1, 1}, CellRule::Terrain).status == SearchStatus::NoPath);
    CHECK(astar_search(g, {1, 0}, {0, 1}, CellRule::Terrain).status == SearchStatus::NoPath);
  }
}

TEST_CASE("released EGO's guide A* cuts corners when asked", "[astar]") {
  Grid2D<uint8_t> g(2, 2);
  g(1, 0) = 1;
  g(0, 1) = 1;
  AStarParams cut;
  cut.corner_cutting = true;
  const GridPath p = astar_search(g, {0, 0}, {1, 1}, CellRule::Occupancy, cut);
  REQUIRE(p.status == SearchStatus::Found);
  CHECK(p.cost == Approx(std::sqrt(2.0)));
  CHECK(p.cells == std::vector<Cell>{{0, 0}, {1, 1}});
  // The target cell itself must still be free.
  g(1, 1) = 1;
  CHECK(astar_search(g, {0, 0}, {1, 1}, CellRule::Occupancy, cut).status == SearchStatus::NoPath);
}

TEST_CASE("without re-queueing, as released EGO, A* finds the same cells but not always the shortest path",
          "[astar]") {
  TestRng rng(20261222);
  AStarParams released;
  released.requeue = false;
  AStarSearch optimal, eg(released);
  int longer = 0, found = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 5 + rng.below(30), h = 5 + rng.below(30);
    const Grid2D<uint8_t> g = random_grid(rng, w, h, 0.3, false);
    const Cell s{rng.below(w), rng.below(h)}, t{rng.below(w), rng.below(h)};
    const GridPath a = optimal.search(g, s, t), b = eg.search(g, s, t);
    REQUIRE(a.status == b.status);
    if (a.status != SearchStatus::Found) continue;
    ++found;
    CHECK(b.cost >= a.cost - 1e-9);
    CHECK(b.cost == Approx(grid_path_cost(GridGraph(g, CellRule::Occupancy), b.cells)));
    if (b.cost > a.cost + 1e-9) ++longer;
  }
  INFO("longer " << longer << " of " << found);
  CHECK(found > 100);
  CHECK(longer > 0);
  CHECK(longer < found / 4);
}

TEST_CASE("A* start and goal edge cases", "[astar]") {
  Grid2D<uint8_t> g(5, 5);
  g(2, 2) = 1;
  CHECK(astar_search(g, {1, 1}, {1, 1}).cost == 0.0);
  CHECK(astar_search(g, {1, 1}, {1, 1}).cells.size() == 1);
  CHECK(astar_search(g, {2, 2}, {0, 0}).status == SearchStatus::NoPath);
  CHECK(astar_search(g, {0, 0}, {2, 2}).status == SearchStatus::NoPath);
  CHECK(astar_search(g, {-1, 0}, {0, 0}).status == SearchStatus::NoPath);
  CHECK(astar_search(g, {0, 0}, {5, 0}).status == SearchStatus::NoPath);
}

TEST_CASE("A* honours the expansion cap", "[astar]") {
  Grid2D<uint8_t> g(50, 50);
  for (int y = 0; y < 45; ++y) g(25, y) = 1;  // a wall forces a detour
  AStarParams params;
  params.max_expansions = 30;
  AStarSearch capped(params);
  const GridPath p = capped.search(g, {0, 0}, {49, 0});
  CHECK(p.status == SearchStatus::CapReached);
  CHECK(p.expansions == 30);
  CHECK(p.cells.empty());
  const GridPath full = astar_search(g, {0, 0}, {49, 0});
  REQUIRE(full.status == SearchStatus::Found);
  params.max_expansions = static_cast<int>(full.expansions);
  CHECK(AStarSearch(params).search(g, {0, 0}, {49, 0}).status == SearchStatus::Found);
  params.max_expansions = static_cast<int>(full.expansions) - 1;
  CHECK(AStarSearch(params).search(g, {0, 0}, {49, 0}).status == SearchStatus::CapReached);
}

TEST_CASE("A* is deterministic and reuses its buffers correctly", "[astar]") {
  TestRng rng(99);
  const Grid2D<uint8_t> grid = random_grid(rng, 60, 40, 0.25, false);
  const Grid2D<uint8_t> other = random_grid(rng, 13, 70, 0.1, false);
  AStarSearch reused;
  const GridPath first = reused.search(grid, {0, 0}, {59, 39});
  reused.search(other, {0, 0}, {12, 69});
  const GridPath again = reused.search(grid, {0, 0}, {59, 39});
  const GridPath fresh = astar_search(grid, {0, 0}, {59, 39});
  CHECK(first.cells == again.cells);
  CHECK(first.cells == fresh.cells);
  CHECK(first.expansions == fresh.expansions);
}

TEST_CASE("weighted A* stays within its bound", "[astar]") {
  TestRng rng(5);
  AStarParams params;
  params.heuristic_weight = 1.5;
  AStarSearch weighted(params);
  AStarSearch optimal;
  for (int trial = 0; trial < 50; ++trial) {
    const Grid2D<uint8_t> grid = random_grid(rng, 40, 40, 0.25, false);
    const Cell s{rng.below(40), rng.below(40)};
    const Cell t{rng.below(40), rng.below(40)};
    const GridPath o = optimal.search(grid, s, t);
    const GridPath w = weighted.search(grid, s, t);
    REQUIRE(o.status == w.status);
    if (o.status == SearchStatus::Found) {
      CHECK(w.cost >= o.cost - 1e-9);
      CHECK(w.cost <= 1.5 * o.cost + 1e-9);
    }
  }
}

TEST_CASE("A* parameters are described", "[astar]") {
  AStarParams p;
  ParamTable t;
  p.describe(t);
  REQUIRE(t.find("max_expansions") != nullptr);
  REQUIRE(t.find("heuristic_weight") != nullptr);
  std::vector<std::string> errors;
  t.apply(nlohmann::json{{"heuristic_weight", 0.5}}, "", errors);
  CHECK(errors.size() == 1);  // below 1 the search is no longer a bounded A*
}
