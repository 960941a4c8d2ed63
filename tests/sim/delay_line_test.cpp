// The fixed delay of scans and trajectories on the step grid.
#include <catch2/catch.hpp>
#include <string>

#include "sim/delay_line.hpp"

using namespace ranav;

TEST_CASE("a delay line hands a value out exactly its delay later, the newest first", "[sim][delay]") {
  CHECK(delay_steps(0.0, 0.01) == 0);
  CHECK(delay_steps(0.06, 0.01) == 6);    // 0.06 / 0.01 rounds to 5.999...
  CHECK(delay_steps(0.065, 0.01) == 7);   // rounded up to the step grid
  CHECK(delay_steps(0.02, 0.005) == 4);
  DelayLine<std::string> line(3);
  line.push(10, "a");
  CHECK_FALSE(line.take_due(12));
  CHECK(line.take_due(13) == std::string("a"));
  CHECK(line.empty());
  line.push(20, "b");
  line.push(21, "c");
  CHECK(line.take_due(25) == std::string("c"));  // b is older and dropped
  DelayLine<int> none(0);
  none.push(4, 7);
  CHECK(none.take_due(4) == 7);  // no delay: out in the step it came in
}
