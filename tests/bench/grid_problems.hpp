// The grid-search problems the micro-benchmarks share: an n x n grid with
// `percent` % blocked cells (a fixed seed per size and density), the start
// near the left edge and the goal near the right edge, both kept free.
#pragma once
#include <cstdint>

#include "common/grid.hpp"

namespace ranav::bench {

inline uint64_t splitmix(uint64_t& s) {
  uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct GridProblem {
  Grid2D<uint8_t> grid;
  Cell start;
  Cell goal;
};

inline GridProblem make_problem(int n, int percent, double resolution = 1.0) {
  GridProblem p{Grid2D<uint8_t>(n, n, resolution), {0, n / 8}, {n - 1, n - 1 - n / 8}};
  uint64_t s = 12345 + static_cast<uint64_t>(n) * 100 + static_cast<uint64_t>(percent);
  for (size_t i = 0; i < p.grid.size(); ++i)
    p.grid.at_index(i) = static_cast<int>(splitmix(s) % 100) < percent ? 1 : 0;
  p.grid[p.start] = 0;
  p.grid[p.goal] = 0;
  return p;
}

}  // namespace ranav::bench
