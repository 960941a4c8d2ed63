// Google Benchmarks of R-A* against A* on the problems of search_bench.cpp
// (50x50 and 256x256 grids, open and 20 % random obstacles) with a risk map
// of zeros, so that both return paths of the same length: the difference is
// the heuristic (the paper's Euclidean h expands more cells on an 8-connected
// grid than the octile h of A*) and R-A*'s per-expansion cost. The
// `expansions` counter separates the two.
//
//   build-x/ranav_microbench --benchmark_filter='AStar'
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "baselines/astar/astar.hpp"
#include "planning/risk_informed_astar.hpp"

namespace {

using namespace ranav;

uint64_t splitmix(uint64_t& s) {
  uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The same n x n grids as search_bench.cpp: `percent` % blocked (fixed seed),
// start near the left edge, goal near the right edge, both free.
struct Problem {
  Grid2D<uint8_t> grid;
  Cell start;
  Cell goal;
};

Problem make_problem(int n, int percent) {
  Problem p{Grid2D<uint8_t>(n, n, 0.1), {0, n / 8}, {n - 1, n - 1 - n / 8}};
  uint64_t s = 12345 + static_cast<uint64_t>(n) * 100 + static_cast<uint64_t>(percent);
  for (size_t i = 0; i < p.grid.size(); ++i)
    p.grid.at_index(i) = static_cast<int>(splitmix(s) % 100) < percent ? 1 : 0;
  p.grid[p.start] = 0;
  p.grid[p.goal] = 0;
  return p;
}

void run_rastar(benchmark::State& state, const std::string& heuristic) {
  const Problem p = make_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  RiskParams rp;
  rp.resolution = p.grid.resolution();
  const RiskGridMap risk(p.grid.width(), p.grid.height(), p.grid.resolution(), p.grid.origin(), rp);
  RAStarParams params;
  params.heuristic = heuristic;
  RiskInformedAStar search(params);
  long expansions = 0;
  for (auto _ : state) {
    const RAStarResult r = search.search(p.grid, risk, {}, p.start, p.goal);
    if (r.status != RAStarResult::Status::Found) state.SkipWithError("no path");
    expansions = r.expansions;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
}

void BM_RAStarEuclidean(benchmark::State& state) { run_rastar(state, "euclidean"); }
void BM_RAStarOctile(benchmark::State& state) { run_rastar(state, "octile"); }

void BM_AStarReference(benchmark::State& state) {
  const Problem p = make_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  AStarSearch search;
  long expansions = 0;
  for (auto _ : state) {
    const GridPath r = search.search(p.grid, p.start, p.goal);
    if (r.status != SearchStatus::Found) state.SkipWithError("no path");
    expansions = r.expansions;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
}

void grid_args(benchmark::internal::Benchmark* b) {
  for (int n : {50, 256})
    for (int percent : {0, 20}) b->Args({n, percent});
  b->ArgNames({"n", "obstacle_pct"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_AStarReference)->Apply(grid_args);
BENCHMARK(BM_RAStarEuclidean)->Apply(grid_args);
BENCHMARK(BM_RAStarOctile)->Apply(grid_args);

}  // namespace
