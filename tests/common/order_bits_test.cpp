#include "common/order_bits.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "common/rng.hpp"

using namespace ranav;

TEST_CASE("order_bits orders as the doubles do, zeros and signs included", "[common]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  std::vector<double> v = {-inf, -1e300, -2.5, -1.0, -tiny, -0.0, 0.0, tiny, 1e-300, 0.5, 1.0,
                           std::nextafter(1.0, 2.0), 3.0, 1e300, inf};
  RandomStream rng(7, "order_bits", 0, "values");
  for (int i = 0; i < 600; ++i) {
    const double mag = std::pow(10.0, 40.0 * rng.uniform01() - 20.0);
    v.push_back(rng.uniform01() < 0.5 ? -mag : mag);
  }
  long wrong = 0, pairs = 0;
  for (double a : v)
    for (double b : v) {
      wrong += (a < b) != (order_bits(a) < order_bits(b));
      wrong += (a == b) != (order_bits(a) == order_bits(b));
      ++pairs;
    }
  CHECK(wrong == 0);
  CHECK(pairs == static_cast<long>(v.size() * v.size()));
  CHECK(order_bits(-0.0) == order_bits(0.0));
  CHECK(order_bits(-tiny) < order_bits(0.0));
}
