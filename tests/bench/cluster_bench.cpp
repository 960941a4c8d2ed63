// Google Benchmark of the scan clustering every closed-loop planner runs on
// each 2-D scan (10 Hz): a 360-degree, 0.5-degree scan of a street corner with
// buildings and parked cars (each a box search over 90 yaws) and people
// (circle fits), with 1 cm range noise.
//
//   build/ranav_microbench --benchmark_filter='ClusterScan'
#include <benchmark/benchmark.h>

#include "common/rng.hpp"
#include "perception/scan_clustering.hpp"
#include "tests/support/synthetic_scan.hpp"

namespace {

using namespace ranav;
using namespace ranav::test;

Scan street_corner_scan() {
  std::vector<SynthObject> world{
      building(0, Vec2(6.0, 4.0), Vec2(2.5, 1.5), 0.2),   building(1, Vec2(-5.0, 5.5), Vec2(1.5, 2.5), -0.4),
      building(2, Vec2(-6.5, -4.0), Vec2(2.0, 1.0), 0.9), building(3, Vec2(3.0, -7.0), Vec2(3.0, 1.0), 0.0),
      person(6, Vec2(2.0, 1.5)),                          person(7, Vec2(-2.5, -1.0)),
      person(8, Vec2(0.5, -3.0))};
  for (int id : {4, 5}) {
    SynthObject car = building(id, id == 4 ? Vec2(-1.0, 3.5) : Vec2(4.0, -2.5), Vec2(2.1, 0.9), id == 4 ? 0.1 : 1.3);
    car.cls = SemanticClass::Vehicle;
    world.push_back(car);
  }
  SensorSpec s;
  s.range_noise = 0.01;
  RandomStream rng(3, "bench", 0, "street corner");
  return make_scan(world, Vec2::Zero(), 0.0, s, &rng);
}

void BM_ClusterScan(benchmark::State& state) {
  const Scan scan = street_corner_scan();
  const ClusteringParams params;
  size_t clusters = 0;
  for (auto _ : state) {
    const std::vector<ScanCluster> c = cluster_scan(scan, params);
    clusters = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_ClusterScan);

}  // namespace
