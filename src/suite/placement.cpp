#include "suite/placement.hpp"

#include <algorithm>
#include <cmath>

#include "suite/draw.hpp"

namespace ranav {

std::vector<CarGap> park_cars(SceneBuilder& b, RandomStream& rng, double y, double from, double to, int dir,
                              double gap_lo, double gap_hi) {
  std::vector<CarGap> gaps;
  const double d = dir < 0 ? -1.0 : 1.0;
  double x = from;  // near end of the next car
  while ((to - x) * d > 0.0) {
    b.vehicle(Vec2(x + d * kCarSize.x() / 2.0, y), kCarSize);
    x += d * kCarSize.x();
    const double g = draw_between(rng, gap_lo, gap_hi);
    if ((to - (x + d * g)) * d <= 0.0) break;
    gaps.push_back({x + d * g / 2.0, g});
    x += d * g;
  }
  return gaps;
}

std::optional<Vec2> free_spot(const SceneBuilder& b, RandomStream& rng, const Vec2& lo, const Vec2& hi,
                              double clearance, int tries) {
  for (int i = 0; i < tries; ++i) {
    const Vec2 p(draw_between(rng, lo.x(), hi.x()), draw_between(rng, lo.y(), hi.y()));
    if (b.clearance(p) >= clearance) return p;
  }
  return std::nullopt;
}

double draw_trigger(RandomStream& rng, double lateral, double lo, double hi) {
  const double floor = std::max(lo, lateral + 0.5);
  return draw_between(rng, floor, std::max(hi, floor));
}

double draw_trigger_after_start(RandomStream& rng, const Vec2& p, double lo, double hi) {
  return std::min(draw_trigger(rng, std::abs(p.y()), lo, hi), p.norm() - 0.3);
}

double exit_jitter_deg(double free, double depth, double max_deg) {
  if (!(free > 0.0)) return 0.0;
  if (!(depth > 0.0)) return max_deg;
  return std::min(max_deg, rad2deg(std::atan(free / depth)));
}

}  // namespace ranav
