#include "suite/doorway.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "suite/draw.hpp"
#include "suite/placement.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

void DoorwayParams::describe(ParamTable& t) {
  common.describe(t);
  t.add("half_width_min", half_width_min, "track to each façade, lowest (m)", 1.0, 10);
  t.add("half_width_max", half_width_max, "track to each façade, highest (m)", 1.0, 10);
  t.add("recess_width_min", recess_width_min, "narrowest recess (m)", 0.7, 5);
  t.add("recess_width_max", recess_width_max, "widest recess (m)", 0.7, 5);
  t.add("recess_depth_min", recess_depth_min, "shallowest recess (m)", 0.6, 5);
  t.add("recess_depth_max", recess_depth_max, "deepest recess (m)", 0.6, 5);
  t.add("recesses_min", recesses_min, "fewest recesses per side", 1, 20);
  t.add("recesses_max", recesses_max, "most recesses per side", 1, 20);
  t.add("starter_x_min", starter_x_min, "the starter's recess, lowest fraction of L", 0.1, 0.95);
  t.add("starter_x_max", starter_x_max, "the starter's recess, highest fraction of L", 0.1, 0.95);
  t.add("trigger_min", trigger_min, "nominal trigger distance, lowest (m)", 0.5, 30);
  t.add("trigger_max", trigger_max, "nominal trigger distance, highest (m)", 0.5, 30);
  t.add("trigger_sight_p", trigger_sight_p, "probability that a line-of-sight trigger (4 m) is added", 0, 1);
  t.add("along_p", along_p, "probability that the starter walks out and along the corridor", 0, 1);
  t.add("heading_jitter_max", heading_jitter_max, "per-trial heading jitter bound (deg)", 0, 45);
  t.add("standing_p", standing_p, "probability that each other recess holds a standing person", 0, 1);
  t.add("walker_p", walker_p, "probability of a walker coming down the corridor", 0, 1);
}

namespace {

struct Recess {
  double x = 0.0, width = 0.0, depth = 0.0;
};

/// Recess centres at least 3 m apart inside [lo, hi]; `first`, when set, is
/// placed before the others.
std::vector<Recess> draw_recesses(const DoorwayParams& p, RandomStream& rng, int count, double lo, double hi,
                                  const Recess* first) {
  std::vector<Recess> out;
  if (first) out.push_back(*first);
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 50; ++tries) {
    const double x = draw_between(rng, lo, hi);
    if (std::any_of(out.begin(), out.end(), [&](const Recess& r) { return std::abs(r.x - x) < 3.0; })) continue;
    out.push_back({x, draw_between(rng, p.recess_width_min, p.recess_width_max),
                   draw_between(rng, p.recess_depth_min, p.recess_depth_max)});
  }
  std::sort(out.begin(), out.end(), [](const Recess& a, const Recess& b) { return a.x < b.x; });
  return out;
}

/// One façade at distance `h` on side `sign` (-1 south, +1 north): a strip of
/// depth max-recess-depth cut by the recesses, each closed at its own depth,
/// and a block behind. Returns the strip depth.
double facade(SceneBuilder& b, RandomStream& rng, const std::vector<Recess>& recesses, double h, double sign,
              double x_lo, double x_hi) {
  double strip = 0.0;
  for (const auto& r : recesses) strip = std::max(strip, r.depth);
  const double height = draw_between(rng, 8.0, 15.0);
  double x = x_lo - 1.0;
  for (const auto& r : recesses) {
    const double end = r.x - r.width / 2.0;
    if (end > x) b.building(Vec2((x + end) / 2.0, sign * (h + strip / 2.0)), Vec2(end - x, strip), height);
    if (r.depth < strip - 1e-9)
      b.building(Vec2(r.x, sign * (h + (r.depth + strip) / 2.0)), Vec2(r.width, strip - r.depth), height);
    x = r.x + r.width / 2.0;
  }
  b.building(Vec2((x + x_hi + 1.0) / 2.0, sign * (h + strip / 2.0)), Vec2(x_hi + 1.0 - x, strip), height);
  b.building(Vec2((x_lo + x_hi) / 2.0, sign * (h + strip + 2.5)), Vec2(x_hi - x_lo + 2.0, 5.0), height);
  return strip;
}

/// Depth (from the façade plane) of a person standing in recess `r`.
double recess_depth_of_person(const Recess& r, RandomStream& rng) {
  const double lo = kPersonRadius + 0.05, hi = std::max(lo, r.depth - kPersonRadius - 0.05);
  return std::clamp(draw_between(rng, 0.4, 0.7) * r.depth, lo, hi);
}

}  // namespace

nlohmann::ordered_json Doorway::draft(RandomStream& rng, const std::string& scene_name) const {
  const DoorwayParams& p = params;
  const double L = draw_between(rng, p.common.length_min, p.common.length_max);
  SceneBuilder b(p.common, L);
  const double x_lo = -3.0, x_hi = L + 3.0;
  const double h_near = draw_between(rng, p.half_width_min, p.half_width_max);
  const double h_far = draw_between(rng, p.half_width_min, p.half_width_max);

  const Recess mine{draw_between(rng, p.starter_x_min, p.starter_x_max) * L,
                    draw_between(rng, p.recess_width_min, p.recess_width_max),
                    draw_between(rng, p.recess_depth_min, p.recess_depth_max)};
  const auto near = draw_recesses(p, rng, draw_int(rng, p.recesses_min, p.recesses_max), 0.5, L - 0.5, &mine);
  const auto far = draw_recesses(p, rng, draw_int(rng, p.recesses_min, p.recesses_max), 0.5, L - 0.5, nullptr);
  const double strip_near = facade(b, rng, near, h_near, -1.0, x_lo, x_hi);
  const double strip_far = facade(b, rng, far, h_far, +1.0, x_lo, x_hi);
  b.set_bounds(Vec2(x_lo, -(h_near + strip_near)), Vec2(x_hi, h_far + strip_far));

  // The starter walks out of its recess: across the corridor, or out and
  // along it (toward the robot or away).
  StarterSpec s;
  const double inside = recess_depth_of_person(mine, rng);
  s.position = Vec2(mine.x, -(h_near + inside));
  const double room = mine.width / 2.0 - kPersonRadius - p.common.position_jitter;
  double jitter = exit_jitter_deg(room, inside, p.heading_jitter_max);
  const bool along = draw_chance(rng, p.along_p);
  if (along) {
    const double y_out = -(h_near - 0.7);
    const double run = draw_between(rng, 3.0, 6.0) * (draw_chance(rng, 0.5) ? 1.0 : -1.0);
    s.waypoints = {Vec2(mine.x, y_out), Vec2(mine.x + run, y_out)};
    // The along leg turns with the jitter: keep it off the façade and the track.
    jitter = std::min(jitter, exit_jitter_deg(0.4, std::abs(run), p.heading_jitter_max));
  } else {
    s.waypoints = {Vec2(mine.x, h_far - 0.6)};
  }
  s.heading_jitter_deg = jitter;
  s.trigger_distance = draw_trigger(rng, h_near + inside, p.trigger_min, p.trigger_max);
  if (draw_chance(rng, p.trigger_sight_p)) s.sight_range = 4.0;
  b.starter(s);

  for (const auto& r : near)
    if (r.x != mine.x && draw_chance(rng, p.standing_p)) b.standing_person(Vec2(r.x, -(h_near + recess_depth_of_person(r, rng))));
  for (const auto& r : far)
    if (draw_chance(rng, p.standing_p)) b.standing_person(Vec2(r.x, h_far + recess_depth_of_person(r, rng)));
  const bool walker = draw_chance(rng, p.walker_p);
  if (walker) {
    const bool north = draw_chance(rng, 0.5);
    const double h = north ? h_far : h_near;
    const double y = (north ? 1.0 : -1.0) * draw_between(rng, 0.9, std::max(0.9, h - 0.6));
    b.walker(Vec2(x_hi - 0.5, y), {Vec2(x_lo + 0.5, y)}, draw_between(rng, 1.0, 1.4), false);
  }

  std::ostringstream d;
  d << "Generated doorway: a " << round_mm(L) << " m corridor " << round_mm(h_near + h_far)
    << " m wide with recesses; a person in one walks out " << (along ? "and along the corridor" : "across it")
    << (walker ? ", while a walker comes down the corridor" : "") << ". See docs/suite.md.";
  b.set_description(d.str());
  return b.document(scene_name, draw_chance(rng, 0.5));
}

}  // namespace ranav
