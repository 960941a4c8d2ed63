// Small helpers for drawing scene geometry from a RandomStream.
#pragma once
#include <cstdint>

#include "common/rng.hpp"

namespace ranav {

/// Uniform in [lo, hi]; lo when hi <= lo.
inline double draw_between(RandomStream& rng, double lo, double hi) { return hi > lo ? rng.uniform(lo, hi) : lo; }

/// Uniform integer in [lo, hi]; lo when hi <= lo.
inline int draw_int(RandomStream& rng, int lo, int hi) {
  return hi > lo ? lo + static_cast<int>(rng.index(static_cast<uint64_t>(hi - lo + 1))) : lo;
}

/// True with probability p.
inline bool draw_chance(RandomStream& rng, double p) { return rng.uniform01() < p; }

}  // namespace ranav
