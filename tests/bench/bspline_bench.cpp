// Google Benchmark of the B-spline's peak speed, the time reallocation's test
// in every EGO-style back end: the exact per-segment maximum
// (UniformBspline::max_velocity) beside the search it replaced (16 samples
// and 60 golden-section steps a segment, kept here only as the reference the
// ratio is measured against). A plan's spline has 20 to 40 control points.
//
//   build/ranav_microbench --benchmark_filter='PeakSpeed'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "common/rng.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace {

using namespace ranav;

UniformBspline random_spline(int n) {
  RandomStream rng(7);
  ControlPoints q(2, n);
  Vec2 p = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    p += Vec2(0.4 + 0.2 * rng.uniform01(), 0.3 * (rng.uniform01() - 0.5));
    q.col(i) = p;
  }
  return UniformBspline(q, 0.2, 0.0);
}

double golden_section_peak(const UniformBspline& sp) {
  const int n = 16;
  double best = 0.0;
  for (int k = 0; k < sp.num_segments(); ++k) {
    const double tk = sp.start_time() + k * sp.ts();
    const auto speed2 = [&](double s) { return sp.velocity(tk + s * sp.ts()).squaredNorm(); };
    int i_best = 0;
    double v_best = -1.0;
    for (int i = 0; i <= n; ++i) {
      const double v = speed2(static_cast<double>(i) / n);
      if (v > v_best) {
        v_best = v;
        i_best = i;
      }
    }
    double lo = std::max(0.0, (i_best - 1.0) / n), hi = std::min(1.0, (i_best + 1.0) / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    double fa = speed2(a), fb = speed2(b);
    for (int it = 0; it < 60; ++it) {
      if (fa > fb) {
        hi = b;
        b = a;
        fb = fa;
        a = hi - g * (hi - lo);
        fa = speed2(a);
      } else {
        lo = a;
        a = b;
        fa = fb;
        b = lo + g * (hi - lo);
        fb = speed2(b);
      }
    }
    best = std::max({best, v_best, fa, fb});
  }
  return std::sqrt(best);
}

void BM_PeakSpeedExact(benchmark::State& state) {
  const UniformBspline sp = random_spline(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(sp.max_velocity());
  state.counters["peak_mps"] = sp.max_velocity();
}

void BM_PeakSpeedGoldenSection(benchmark::State& state) {
  const UniformBspline sp = random_spline(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(golden_section_peak(sp));
  state.counters["peak_mps"] = golden_section_peak(sp);
}

}  // namespace

BENCHMARK(BM_PeakSpeedExact)->Arg(20)->Arg(40);
BENCHMARK(BM_PeakSpeedGoldenSection)->Arg(20)->Arg(40);
