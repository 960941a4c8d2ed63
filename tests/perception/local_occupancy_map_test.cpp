#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "perception/local_occupancy_map.hpp"
#include "tests/support/synthetic_scan.hpp"

using namespace ranav;
using namespace ranav::test;
using CellState = LocalOccupancyMap::CellState;

namespace {

SensorSpec sensor(double res_deg = 0.5) {
  SensorSpec s;
  s.range = 10.0;
  s.resolution_deg = res_deg;
  return s;
}

OccupancyParams params(const std::string& mode) {
  OccupancyParams p;
  p.mode = mode;
  return p;
}


}  // namespace

TEST_CASE("accumulate mode: hits occupied, rays clear, shadows stay unknown", "[perception][occupancy]") {
  // A wall-like building face at y = 3 (from x = -2 to 2).
  const std::vector<SynthObject> world{building(0, Vec2(0.0, 3.5), Vec2(2.0, 0.5))};
  LocalOccupancyMap map(params("accumulate"));
  map.update(make_scan(world, Vec2::Zero(), 0.0, sensor()));
  CHECK(map.state(Vec2(0.0, 3.02)) == CellState::Occupied);
  CHECK(map.state(Vec2(1.0, 3.02)) == CellState::Occupied);
  CHECK(map.state(Vec2(0.0, 1.5)) == CellState::Free);
  CHECK(map.state(Vec2(0.0, 5.0)) == CellState::Unknown);  // behind the face
  CHECK(map.state(Vec2(100.0, 0.0)) == CellState::Unknown);  // outside the window
  SECTION("inflation grows obstacles by its radius in queries and the exported grid") {
    CHECK(map.occupied(Vec2(0.0, 3.05)));
    CHECK(map.occupied(Vec2(0.0, 2.85)));   // 0.15 m in front of the face
    CHECK_FALSE(map.occupied(Vec2(0.0, 2.65)));
    CHECK_FALSE(map.occupied(Vec2(0.0, 5.0)));  // unknown is free
    const Grid2D<uint8_t> g = map.to_grid();
    for (const Vec2& p : {Vec2(0.0, 3.05), Vec2(0.0, 2.85), Vec2(0.0, 2.65), Vec2(-3.0, 1.0)}) {
      const Cell c = g.world_to_cell(p);
      REQUIRE(g.in_bounds(c));
      CHECK((g[c] == LocalOccupancyMap::kOccupied) == map.occupied(p));
    }
    CHECK(g.resolution() == 0.1);
  }
}

TEST_CASE("the inflated grid is every cell within the inflation radius of an occupied cell", "[perception][occupancy]") {
  // Faces, a rotated building and people: long runs of occupied cells and
  // lone ones, near each other and at the window's edge.
  const std::vector<SynthObject> world{building(0, Vec2(0.0, 3.5), Vec2(2.0, 0.5)),
                                       building(1, Vec2(-4.0, -3.0), Vec2(1.5, 0.8), 0.6),
                                       person(2, Vec2(2.6, -1.0)), person(3, Vec2(-1.0, -9.7), Vec2::Zero(), 0.2)};
  // Also with a threshold that is no float and a hit that lands a hair above
  // it (0.1 in float is 0.1 + 1.5e-9): the grid must follow state()'s double comparison.
  for (const auto& [mode, threshold] : {std::pair<std::string, double>{"accumulate", 0.5}, {"ego", 0.5},
                                        {"accumulate", 0.1}}) {
    OccupancyParams p = params(mode);
    p.inflation_m = 0.35;
    if (threshold != 0.5) p.l_hit = p.l_occupied = threshold;
    LocalOccupancyMap map(p);
    map.update(make_scan(world, Vec2::Zero(), 0.0, sensor()));
    const Grid2D<uint8_t> g = map.to_grid();
    std::vector<Cell> occupied;
    for (size_t i = 0; i < g.size(); ++i)
      if (map.state(g.cell_center(g.cell_of(i))) == CellState::Occupied) occupied.push_back(g.cell_of(i));
    REQUIRE(occupied.size() > 50);
    const double r_cells2 = (p.inflation_m / p.resolution) * (p.inflation_m / p.resolution);
    int mismatches = 0;
    for (size_t i = 0; i < g.size(); ++i) {
      const Cell c = g.cell_of(i);
      bool near = false;
      for (const Cell& o : occupied) {
        const int dx = c.x - o.x, dy = c.y - o.y;
        near = near || (dx * dx + dy * dy) <= r_cells2 + 1e-9;
      }
      mismatches += near != (g[c] == LocalOccupancyMap::kOccupied);
    }
    INFO(mode << ", l_occupied " << p.l_occupied);
    CHECK(mismatches == 0);
  }
}

TEST_CASE("ego mode forgets cells outside the re-marked region, accumulate mode keeps them", "[perception][occupancy]") {
  // Scan 1 sees a person at (0, 5). Scan 2: a building now hides that spot.
  const std::vector<SynthObject> first{person(0, Vec2(0.0, 5.0))};
  const std::vector<SynthObject> second{person(0, Vec2(0.0, 5.0)), building(1, Vec2(0.0, 2.5), Vec2(1.5, 0.3))};
  LocalOccupancyMap acc(params("accumulate")), ego(params("ego"));
  for (LocalOccupancyMap* m : {&acc, &ego}) m->update(make_scan(first, Vec2::Zero(), 0.0, sensor()));
  const Vec2 person_face(0.0, 4.72);
  CHECK(acc.occupied(person_face));
  CHECK(ego.occupied(person_face));
  for (LocalOccupancyMap* m : {&acc, &ego}) m->update(make_scan(second, Vec2::Zero(), 0.1, sensor()));
  CHECK(acc.occupied(person_face));  // no ray reached it: memory kept
  CHECK_FALSE(ego.occupied(person_face));  // cleared with the box, not re-marked
  CHECK(ego.state(person_face) == CellState::Unknown);
  CHECK(ego.occupied(Vec2(0.0, 2.22)));  // the new face is marked in both
  CHECK(acc.occupied(Vec2(0.0, 2.22)));

  SECTION("accumulate clears a cell once a ray passes through it") {
    const std::vector<SynthObject> empty;
    acc.update(make_scan(empty, Vec2::Zero(), 0.2, sensor()));
    acc.update(make_scan(empty, Vec2::Zero(), 0.3, sensor()));
    CHECK_FALSE(acc.occupied(person_face));
    CHECK(acc.state(person_face) == CellState::Free);
  }
}

TEST_CASE("both modes mark the points a sensor without occlusion reports behind a face",
          "[perception][occupancy]") {
  const std::vector<SynthObject> world{building(0, Vec2(0.0, 3.5), Vec2(2.0, 0.5))};
  Scan scan = make_scan(world, Vec2::Zero(), 0.0, sensor());
  const Vec2 behind(0.05, 6.05);
  for (const std::string mode : {"accumulate", "ego"}) {
    LocalOccupancyMap without(params(mode)), with(params(mode));
    without.update(scan);
    CHECK(without.state(behind) != CellState::Occupied);
    Scan through = scan;
    through.hidden.push_back(behind);
    with.update(through);
    CHECK(with.state(behind) == CellState::Occupied);
    CHECK(with.occupied(behind + Vec2(0.0, 0.15)));
  }
}

TEST_CASE("ego mode keeps marks outside its box until they leave the window",
          "[perception][occupancy]") {
  // Released EGO clears a +-5.5 m box per cloud and never clears its fixed
  // map outside it; a window larger than the scene stands in for that map.
  const std::vector<SynthObject> seen{person(0, Vec2(0.0, 7.0))};
  const std::vector<SynthObject> gone{};
  const Vec2 face(0.0, 6.72);
  for (const double window : {20.0, 50.0}) {
    INFO(window);
    OccupancyParams p = params("ego");
    p.ego_box_half_m = 5.5;
    p.window_m = window;
    LocalOccupancyMap map(p);
    map.update(make_scan(seen, Vec2::Zero(), 0.0, sensor()));
    REQUIRE(map.state(face) == CellState::Occupied);
    // The person has left; 8 m from the robot the mark is outside the box.
    map.update(make_scan(gone, Vec2(0.0, -1.3), 0.1, sensor()));
    CHECK(map.state(face) == CellState::Occupied);
    // 17 m away it is outside a 20 m window, still inside a 50 m one.
    map.update(make_scan(gone, Vec2(0.0, -10.3), 0.2, sensor()));
    CHECK((map.state(face) == CellState::Occupied) == (window == 50.0));
  }
}

TEST_CASE("the window rolls with the robot and keeps cells on a fixed lattice", "[perception][occupancy]") {
  const std::vector<SynthObject> world{building(0, Vec2(3.0, 0.0), Vec2(0.5, 2.0))};
  LocalOccupancyMap map(params("accumulate"));
  map.update(make_scan(world, Vec2::Zero(), 0.0, sensor()));
  const Vec2 face(2.53, 0.0);
  REQUIRE(map.state(face) == CellState::Occupied);
  const std::vector<SynthObject> empty;
  // Move 4.37 m west: the face is still in the 20 m window; no ray reaches it.
  map.update(make_scan(empty, Vec2(-4.37, 0.0), 0.1, sensor()));
  CHECK(map.state(face) == CellState::Occupied);
  CHECK(map.grid().origin().x() == Approx(std::floor(-4.37 / 0.1) * 0.1 - 10.0));
  // Far enough east that the face left the window on the west side: dropped.
  map.update(make_scan(empty, Vec2(-9.0, 0.0), 0.2, sensor(1.0)));
  map.update(make_scan(empty, Vec2(-14.0, 0.0), 0.3, sensor(1.0)));
  CHECK(map.state(face) == CellState::Unknown);
}

TEST_CASE("bad map settings are input errors", "[perception][occupancy]") {
  OccupancyParams p;
  p.mode = "memory";
  CHECK_THROWS_AS(LocalOccupancyMap(p), InputError);
}

TEST_CASE("map_bounds: outside a fixed map's edge every cell is occupied, without inflation",
          "[perception][occupancy]") {
  for (const std::string mode : {"accumulate", "ego"}) {
    OccupancyParams p = params(mode);
    p.bounds = "-3,-2.5,4,6";
    LocalOccupancyMap map(p);
    map.update(make_scan({}, Vec2::Zero(), 0.0, sensor()));  // nothing in sight
    CHECK(map.occupied(Vec2(-3.05, 0.0)));
    CHECK_FALSE(map.occupied(Vec2(-2.95, 0.0)));  // inside, one cell from the edge: not inflated
    CHECK(map.occupied(Vec2(4.05, 0.0)));
    CHECK_FALSE(map.occupied(Vec2(3.95, 0.0)));
    CHECK(map.occupied(Vec2(0.0, -2.55)));
    CHECK_FALSE(map.occupied(Vec2(0.0, -2.45)));
    CHECK(map.occupied(Vec2(0.0, 6.05)));
    CHECK(map.occupied(Vec2(9.0, 9.0)));
    CHECK_FALSE(map.occupied(Vec2(1.0, 1.0)));
    CHECK(map.state(Vec2(-3.05, 0.0)) != CellState::Occupied);  // the raw map is what was seen
  }
  OccupancyParams none = params("ego");
  LocalOccupancyMap open(none);
  open.update(make_scan({}, Vec2::Zero(), 0.0, sensor()));
  CHECK_FALSE(open.occupied(Vec2(-3.05, 0.0)));
}

TEST_CASE("map_bounds that are not four numbers with min < max are rejected by name", "[perception][occupancy]") {
  for (const std::string bad : {"1,2,3", "1,2,3,4,5", "a,0,1,1", "0,0,0,1", "2,0,1,1", "0,0,1,nan", ",0,1,1"}) {
    OccupancyParams p;
    p.bounds = bad;
    CHECK_THROWS_WITH(LocalOccupancyMap(p), Catch::Contains("map_bounds") && Catch::Contains(bad));
  }
}
