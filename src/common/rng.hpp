// Counter-based random streams. Every random number in a trial comes from a
// stream keyed by (master seed, scenario name, trial index, purpose), so a
// trial is the same for every planner, every thread count and every shard.
#pragma once
#include <cmath>
#include <cstdint>
#include <string_view>

namespace ranav {

/// SplitMix64 finaliser: a bijective 64-bit mixer.
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// FNV-1a 64-bit hash of a byte string (stable across platforms).
inline uint64_t fnv1a64(std::string_view s, uint64_t h = 0xCBF29CE484222325ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

/// A reproducible stream: value k is splitmix64(key + k * golden), so the
/// stream can be re-created and indexed without hidden state elsewhere.
class RandomStream {
 public:
  RandomStream(uint64_t master_seed, std::string_view scenario, uint64_t trial,
               std::string_view purpose)
      : key_(splitmix64(splitmix64(splitmix64(master_seed) ^ fnv1a64(scenario)) ^
                        splitmix64(trial)) ^
             fnv1a64(purpose)) {}
  explicit RandomStream(uint64_t key) : key_(key) {}

  /// Next raw 64-bit value.
  uint64_t next_u64() { return splitmix64(key_ + 0x9E3779B97F4A7C15ull * counter_++); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Normal(mean, sd) by Box-Muller; written here because std:: distributions
  /// differ between standard libraries.
  double normal(double mean, double sd) {
    double u1 = uniform01();
    const double u2 = uniform01();
    if (u1 < 1e-300) u1 = 1e-300;
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Uniform index in [0, n).
  uint64_t index(uint64_t n) { return n == 0 ? 0 : next_u64() % n; }
  /// A derived, independent stream for a sub-purpose.
  RandomStream child(std::string_view purpose) const {
    return RandomStream(splitmix64(key_ ^ fnv1a64(purpose)));
  }

 private:
  uint64_t key_;
  uint64_t counter_ = 0;
};

}  // namespace ranav
