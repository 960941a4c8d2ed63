// The local occupancy map's size comes from two parameters; a window that is
// too fine for its size is an InputError naming both, not a 40 GB allocation.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "common/resource_limits.hpp"
#include "perception/local_occupancy_map.hpp"

using namespace ranav;

TEST_CASE("an occupancy map window with more cells than the grid limit is refused") {
  OccupancyParams p;
  p.window_m = 1000;
  p.resolution = 0.01;  // 100000 cells a side
  CHECK_THROWS_WITH(LocalOccupancyMap(p),
                    Catch::Contains("map_window_m / map_resolution = 100000 cells a side") &&
                        Catch::Contains("exceed the limit of 16777216"));
  p.window_m = 409.6;
  p.resolution = 0.1;  // 4096 cells a side: exactly the limit
  LocalOccupancyMap at_limit(p);
  CHECK(at_limit.grid().width() == 4096);
}
