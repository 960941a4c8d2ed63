#include "pathbench/sample_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ranav {

double percentile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[hi] - sorted[lo]);
}

SampleStats sample_stats(const std::vector<double>& values) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  SampleStats s;
  s.n = static_cast<int>(v.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (v.empty()) {
    s.mean = s.median = s.p025 = s.p975 = nan;
    return s;
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;  // ascending order: a defined summation order
  s.mean = sum / static_cast<double>(v.size());
  s.median = percentile_sorted(v, 0.5);
  s.p025 = percentile_sorted(v, 0.025);
  s.p975 = percentile_sorted(v, 0.975);
  return s;
}

}  // namespace ranav
