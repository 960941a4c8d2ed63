#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "pathbench/sample_stats.hpp"

using namespace ranav;

TEST_CASE("mean, median and 95 % interval by linear interpolation, non-finite values left out") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SampleStats s = sample_stats({5, 1, nan, 4, 2, 3, std::numeric_limits<double>::infinity()});
  CHECK(s.n == 5);
  CHECK(s.mean == Approx(3.0));
  CHECK(s.median == Approx(3.0));
  CHECK(s.p025 == Approx(1.1));  // position 0.025 x 4 = 0.1 between 1 and 2
  CHECK(s.p975 == Approx(4.9));
  const SampleStats e = sample_stats({nan});
  CHECK(e.n == 0);
  CHECK(std::isnan(e.mean));
  CHECK(sample_stats({2, 4}).median == Approx(3.0));
}
