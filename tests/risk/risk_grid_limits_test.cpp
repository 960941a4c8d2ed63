// A risk grid's size comes from its area and the resolution parameter; one
// beyond the grid limit is an InputError, also where the cell count would
// overflow an int.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "risk/risk_grid_map.hpp"

using namespace ranav;

TEST_CASE("a risk grid with more cells than the grid limit is refused") {
  RiskParams p;
  p.resolution = 1e-3;  // 16 m at 1 mm: 16000 x 16000 cells
  CHECK_THROWS_WITH(RiskGridMap::covering(Vec2(-8, -8), Vec2(8, 8), p),
                    Catch::Contains("risk grid: the area at resolution 0.001") &&
                        Catch::Contains("256000000 cells exceed the limit of 16777216"));
  // 1e7 m at 1 mm would overflow int before the product was formed.
  CHECK_THROWS_AS(RiskGridMap::covering(Vec2(0, 0), Vec2(1e7, 1), p), InputError);
  CHECK_THROWS_WITH(RiskGridMap(5000, 5000, 0.1, Vec2::Zero()), Catch::Contains("risk grid: 5000 x 5000: 25000000 cells"));
  p.resolution = 0.1;
  CHECK(RiskGridMap::covering(Vec2(-8, -8), Vec2(8, 8), p).width() == 160);
}
