// Summary statistics of one metric over the maps of a run.
#pragma once
#include <vector>

namespace ranav {

/// Mean, median and the 95 % interval of a sample.
struct SampleStats {
  int n = 0;            // finite values used
  double mean = 0.0;    // NaN when n == 0 (all below)
  double median = 0.0;
  double p025 = 0.0;    // 2.5th percentile
  double p975 = 0.0;    // 97.5th percentile
};

/// Percentile q in [0, 1] of sorted values by linear interpolation between
/// closest ranks (position q (n - 1), the "type 7" rule of R and NumPy).
double percentile_sorted(const std::vector<double>& sorted, double q);

/// Statistics of the finite values of `values` (NaN and infinities are left out).
SampleStats sample_stats(const std::vector<double>& values);

}  // namespace ranav
