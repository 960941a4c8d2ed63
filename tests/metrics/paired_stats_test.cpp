#include <catch2/catch.hpp>

#include <cmath>

#include "metrics/paired_stats.hpp"

using namespace ranav;

TEST_CASE("binomial tail at 1/2 is the sum of C(n, i) / 2^n worked out by hand", "[metrics][paired]") {
  // n = 7: C = 1, 7, 21, 35, ... over 128.
  CHECK(binomial_half_cdf(0, 7) == Approx(1.0 / 128));
  CHECK(binomial_half_cdf(1, 7) == Approx(8.0 / 128));
  CHECK(binomial_half_cdf(2, 7) == Approx(29.0 / 128));
  CHECK(binomial_half_cdf(3, 7) == Approx(64.0 / 128));  // symmetric: half the mass
  CHECK(binomial_half_cdf(7, 7) == 1.0);
  CHECK(binomial_half_cdf(-1, 7) == 0.0);
  // n = 12: 1 + 12 + 66 = 79 of 4096.
  CHECK(binomial_half_cdf(2, 12) == Approx(79.0 / 4096));
  // No underflow where 2^-n does: n = 2000, k = 0 is 2^-2000 (below a double), k = 1000 is above 1/2.
  CHECK(binomial_half_cdf(1000, 2000) > 0.5);
  CHECK(binomial_half_cdf(1000, 2000) < 0.52);
}

TEST_CASE("exact McNemar p from the discordant pairs, by hand", "[metrics][paired]") {
  // b = 0, c = 5: both tails of Binomial(5, 1/2) at 0: 2 / 32.
  CHECK(mcnemar_exact_p(0, 5) == Approx(2.0 / 32));
  CHECK(mcnemar_exact_p(5, 0) == Approx(2.0 / 32));
  // b = 1, c = 6: n = 7, 2 * (1 + 7) / 128.
  CHECK(mcnemar_exact_p(1, 6) == Approx(16.0 / 128));
  // b = 2, c = 10: 2 * 79 / 4096.
  CHECK(mcnemar_exact_p(2, 10) == Approx(158.0 / 4096));
  // Balanced: the doubled tail exceeds 1 and is capped.
  CHECK(mcnemar_exact_p(3, 3) == 1.0);
  CHECK(mcnemar_exact_p(0, 0) == 1.0);
  // Only the discordant pairs matter: a 1-vs-0 split is never significant.
  CHECK(mcnemar_exact_p(0, 1) == 1.0);
  // A large one-sided table: 2 * 2^-60.
  CHECK(mcnemar_exact_p(0, 60) == Approx(2.0 * std::pow(2.0, -60)));
}

TEST_CASE("cluster bootstrap: estimate over pairs, interval from resampled clusters", "[metrics][paired]") {
  // Two clusters: one all +1 (two pairs), one all 0 (two pairs). A resample
  // of two clusters is {A, A} (mean 1, probability 1/4), {A, B} in either
  // order (0.5, probability 1/2) or {B, B} (0, 1/4): the 2.5 and 97.5
  // percentiles are 0 and 1.
  const std::vector<std::vector<double>> clusters{{1.0, 1.0}, {0.0, 0.0}};
  const PairedDifference d = cluster_bootstrap_mean(clusters, 4000, 7);
  CHECK(d.estimate == Approx(0.5));
  CHECK(d.pairs == 4);
  CHECK(d.clusters == 2);
  CHECK(d.low == Approx(0.0));
  CHECK(d.high == Approx(1.0));
  // The same seed gives the same interval; a 40 % interval (the 30th and 70th
  // percentiles) sits at 0.5: the {A, B} mass spans the 25th to the 75th
  // percentile, and 4000 resamples put its edges within about 1 % of those.
  const PairedDifference again = cluster_bootstrap_mean(clusters, 4000, 7);
  CHECK(again.low == d.low);
  CHECK(again.high == d.high);
  const PairedDifference mid = cluster_bootstrap_mean(clusters, 4000, 7, 0.4);
  CHECK(mid.low == Approx(0.5));
  CHECK(mid.high == Approx(0.5));
}

TEST_CASE("cluster bootstrap weights clusters by their pairs and skips empty clusters", "[metrics][paired]") {
  // The estimate is the mean over pairs (3 pairs of 2 and 1 of -2: 1), not of cluster means (0).
  const std::vector<std::vector<double>> clusters{{2.0, 2.0, 2.0}, {-2.0}, {}};
  const PairedDifference d = cluster_bootstrap_mean(clusters, 2000, 1);
  CHECK(d.estimate == Approx(1.0));
  CHECK(d.pairs == 4);
  CHECK(d.clusters == 2);
  CHECK(d.low >= -2.0);
  CHECK(d.high <= 2.0);
  CHECK(d.low < d.estimate);
  CHECK(d.high > d.estimate);
  const PairedDifference none = cluster_bootstrap_mean({{}, {}}, 100, 1);
  CHECK_FALSE(none.defined());
}
