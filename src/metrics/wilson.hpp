// Wilson score interval for a binomial proportion.
#pragma once

namespace ranav {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// Wilson score interval for k successes in n trials at normal quantile z
/// (1.96 for 95 %). Unlike the Wald interval it stays inside [0, 1] and is
/// honest near 0 % and 100 %, which matters at n = 40. n = 0 gives [0, 1].
Interval wilson_interval(int k, int n, double z = 1.959963984540054);

}  // namespace ranav
