#include "suite/crowd.hpp"

#include <cmath>
#include <sstream>

#include "suite/draw.hpp"
#include "suite/placement.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

void CrowdParams::describe(ParamTable& t) {
  common.describe(t);
  t.add("density_min", density_min, "walkers per m^2 of the crowd area, lowest", 0, 1);
  t.add("density_max", density_max, "walkers per m^2 of the crowd area, highest", 0, 1);
  t.add("starters_min", starters_min, "fewest standing people that start", 0, 10);
  t.add("starters_max", starters_max, "most standing people that start", 0, 10);
  t.add("starter_offset_min", starter_offset_min, "track to a starter, lowest (m)", 1.0, 6);
  t.add("starter_offset_max", starter_offset_max, "track to a starter, highest (m)", 1.0, 6);
  t.add("trigger_min", trigger_min, "nominal trigger distance, lowest (m)", 0.5, 30);
  t.add("trigger_max", trigger_max, "nominal trigger distance, highest (m)", 0.5, 30);
  t.add("avoid_robot_p", avoid_robot_p, "probability that a walker avoids the robot", 0, 1);
  t.add("walker_speed_min", walker_speed_min, "slowest desired speed of a walker (m/s)", 0.1, 3);
  t.add("walker_speed_max", walker_speed_max, "fastest desired speed of a walker (m/s)", 0.1, 3);
}

namespace {

/// The crowd area: x from kAreaInset to L - kAreaInset, |y| <= kAreaHalfWidth.
constexpr double kAreaInset = 1.5, kAreaHalfWidth = 6.0;
/// Where a starter's walk across the track ends, on the far side (m).
constexpr double kCrossTo = 3.0;
/// No walker starts nearer the straight line than this (m): the line is free
/// at t = 0 (docs/suite.md, "the straight line").
constexpr double kOffLine = 1.0;

double draw_sign(RandomStream& rng) { return draw_chance(rng, 0.5) ? 1.0 : -1.0; }

/// Standing people near the track that walk across it by social force when
/// the robot comes near; at least 0.5 m between footprints.
void add_starters(const CrowdParams& p, RandomStream& rng, SceneBuilder& b, double L) {
  const int count = draw_int(rng, p.starters_min, p.starters_max);
  for (int i = 0; i < count; ++i) {
    for (int tries = 0; tries < 20; ++tries) {
      const double side = draw_sign(rng);
      const Vec2 c(draw_between(rng, 0.3, 0.8) * L, side * draw_between(rng, p.starter_offset_min, p.starter_offset_max));
      if (b.clearance(c) < 0.5) continue;
      StarterSpec s;
      s.position = c;
      s.waypoints = {Vec2(c.x(), -side * kCrossTo)};
      s.social_force = true;
      s.trigger_distance = draw_trigger_after_start(rng, c, p.trigger_min, p.trigger_max);
      b.starter(s);
      break;
    }
  }
}

/// Walkers looping edge to edge of the area, alternately across the track
/// and along it, each in a direction of its own.
void add_walkers(const CrowdParams& p, RandomStream& rng, SceneBuilder& b, double L) {
  const double x_lo = kAreaInset, x_hi = L - kAreaInset, edge = kAreaHalfWidth - 0.3;
  const int count = static_cast<int>(std::lround(draw_between(rng, p.density_min, p.density_max) * (x_hi - x_lo) *
                                                 2.0 * kAreaHalfWidth));
  for (int i = 0; i < count; ++i) {
    for (int tries = 0; tries < 20; ++tries) {
      const Vec2 c(draw_between(rng, x_lo, x_hi), draw_sign(rng) * draw_between(rng, kOffLine, edge));
      const double dir = draw_sign(rng);
      const bool across = i % 2 == 0;
      WalkerMotion m{true, draw_chance(rng, p.avoid_robot_p)};
      const double speed = draw_between(rng, p.walker_speed_min, p.walker_speed_max);
      if (b.clearance(c) < 0.3) continue;
      const std::vector<Vec2> ends = across ? std::vector<Vec2>{Vec2(c.x(), dir * edge), Vec2(c.x(), -dir * edge)}
                                            : std::vector<Vec2>{Vec2(dir > 0 ? x_hi : x_lo, c.y()),
                                                                Vec2(dir > 0 ? x_lo : x_hi, c.y())};
      b.walker(c, ends, speed, true, m);
      break;
    }
  }
}

}  // namespace

nlohmann::ordered_json CrowdFamily::draft(RandomStream& rng, const std::string& scene_name) const {
  const CrowdParams& p = params;
  const double L = draw_between(rng, p.common.length_min, p.common.length_max);
  SceneBuilder b(p.common, L);
  b.set_bounds(Vec2(-3.0, -(kAreaHalfWidth + 1.0)), Vec2(L + 3.0, kAreaHalfWidth + 1.0));
  add_starters(p, rng, b, L);
  const size_t starters = b.shapes().size();
  add_walkers(p, rng, b, L);

  std::ostringstream d;
  d << "Generated crowd: a " << round_mm(L) << " m flight through " << b.shapes().size() - starters
    << " social-force walkers crossing an open area, past " << starters
    << " standing people who start across the track. See docs/suite.md.";
  b.set_description(d.str());
  return b.document(scene_name, draw_chance(rng, 0.5));
}

}  // namespace ranav
