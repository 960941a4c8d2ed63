#include <catch2/catch.hpp>

#include "metrics/wilson.hpp"

using namespace ranav;

TEST_CASE("Wilson interval matches the published values at n = 40") {
  // Values from the benchmark-conventions note (percent, one decimal).
  struct Row { int k; double lo, hi; };
  for (Row r : {Row{40, 91.2, 100.0}, Row{38, 83.5, 98.6}, Row{20, 35.2, 64.8}}) {
    const Interval ci = wilson_interval(r.k, 40);
    CHECK(100.0 * ci.low == Approx(r.lo).margin(0.05));
    CHECK(100.0 * ci.high == Approx(r.hi).margin(0.05));
  }
}

TEST_CASE("Wilson interval stays inside [0, 1] and contains the estimate") {
  for (int n : {1, 2, 5, 40, 1000})
    for (int k = 0; k <= n; k += std::max(1, n / 7)) {
      const Interval ci = wilson_interval(k, n);
      CHECK(ci.low >= 0.0);
      CHECK(ci.high <= 1.0);
      CHECK(ci.low <= double(k) / n + 1e-12);
      CHECK(ci.high >= double(k) / n - 1e-12);
    }
  const Interval none = wilson_interval(0, 0);
  CHECK(none.low == 0.0);
  CHECK(none.high == 1.0);
}
