// Paired comparisons of two planners flown on the same trials (common random
// numbers): the exact McNemar test on paired outcomes, and a percentile
// bootstrap over clusters (the suite's scenes) for a paired mean difference.
#pragma once
#include <cstdint>
#include <vector>

namespace ranav {

/// P(X <= k) for X ~ Binomial(n, 1/2), summed exactly in log space (no
/// underflow for large n; 1 for k >= n, 0 for k < 0).
double binomial_half_cdf(int k, int n);

/// Two-sided exact McNemar test: b pairs where the first succeeds and the
/// second fails, c the reverse. p = min(1, 2 P(X <= min(b, c))) for
/// X ~ Binomial(b + c, 1/2); 1 when b + c = 0.
double mcnemar_exact_p(int b, int c);

/// A paired difference with its percentile interval.
struct PairedDifference {
  double estimate = 0.0;  // mean of every pair's difference
  double low = 0.0, high = 0.0;
  int pairs = 0;          // pairs behind the estimate
  int clusters = 0;       // clusters with at least one pair
  bool defined() const { return pairs > 0; }
};

/// The mean of the pairwise differences `clusters[k]` (each cluster's
/// pairs; a cluster may be empty) and its percentile bootstrap interval at
/// `level`: `resamples` times, draw as many clusters as there are with
/// replacement (RandomStream keyed by `seed`), take the mean over their
/// pairs (a resample without a pair is drawn again), and read the interval
/// from the order statistics (linear interpolation). Clusters, not pairs,
/// are resampled because pairs of one cluster share its geometry.
PairedDifference cluster_bootstrap_mean(const std::vector<std::vector<double>>& clusters, int resamples,
                                        uint64_t seed, double level = 0.95);

}  // namespace ranav
