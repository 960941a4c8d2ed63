#include "metrics/paired_stats.hpp"

#include <algorithm>
#include <cmath>

#include "common/rng.hpp"
#include "metrics/trial_record.hpp"

namespace ranav {

double binomial_half_cdf(int k, int n) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  // log C(n, i) - n log 2, summed with the largest term factored out.
  std::vector<double> logs;
  for (int i = 0; i <= k; ++i)
    logs.push_back(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  const double top = *std::max_element(logs.begin(), logs.end());
  double sum = 0.0;
  for (const double l : logs) sum += std::exp(l - top);
  return std::min(1.0, std::exp(top) * sum);
}

double mcnemar_exact_p(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  return std::min(1.0, 2.0 * binomial_half_cdf(std::min(b, c), n));
}

PairedDifference cluster_bootstrap_mean(const std::vector<std::vector<double>>& clusters, int resamples,
                                        uint64_t seed, double level) {
  PairedDifference out;
  std::vector<double> sums, counts;
  double total = 0.0;
  for (const auto& c : clusters) {
    double s = 0.0;
    for (const double d : c) s += d;
    sums.push_back(s);
    counts.push_back(static_cast<double>(c.size()));
    total += s;
    out.pairs += static_cast<int>(c.size());
    out.clusters += c.empty() ? 0 : 1;
  }
  if (out.pairs == 0) return out;
  out.estimate = total / out.pairs;
  RandomStream rng(seed, "cluster_bootstrap", 0, "resample");
  std::vector<double> means;
  const size_t m = clusters.size();
  while (static_cast<int>(means.size()) < resamples) {
    double s = 0.0, n = 0.0;
    for (size_t k = 0; k < m; ++k) {
      const size_t j = rng.index(m);
      s += sums[j];
      n += counts[j];
    }
    if (n > 0.0) means.push_back(s / n);
  }
  const double tail = (1.0 - level) / 2.0 * 100.0;
  out.low = percentile(means, tail);
  out.high = percentile(means, 100.0 - tail);
  return out;
}

}  // namespace ranav
