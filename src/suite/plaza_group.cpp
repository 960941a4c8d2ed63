#include "suite/plaza_group.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "suite/draw.hpp"
#include "suite/placement.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

void PlazaGroupParams::describe(ParamTable& t) {
  common.describe(t);
  t.add("groups_min", groups_min, "fewest groups", 1, 10);
  t.add("groups_max", groups_max, "most groups", 1, 10);
  t.add("group_size_min", group_size_min, "fewest people per group", 1, 10);
  t.add("group_size_max", group_size_max, "most people per group", 1, 10);
  t.add("group_offset_min", group_offset_min, "track to a group centre, lowest (m)", 1.0, 10);
  t.add("group_offset_max", group_offset_max, "track to a group centre, highest (m)", 1.0, 10);
  t.add("group_x_min", group_x_min, "group centre, lowest fraction of L", 0.1, 0.95);
  t.add("group_x_max", group_x_max, "group centre, highest fraction of L", 0.1, 0.95);
  t.add("starts_two_p", starts_two_p, "probability that a group of four or more has starts: 2", 0, 1);
  t.add("trigger_min", trigger_min, "nominal trigger distance of the members, lowest (m)", 0.5, 30);
  t.add("trigger_max", trigger_max, "nominal trigger distance of the members, highest (m)", 0.5, 30);
  t.add("heading_jitter_max", heading_jitter_max, "heading jitter of a starting member (deg)", 0, 45);
  t.add("walkers_min", walkers_min, "fewest steady walkers crossing the plaza", 0, 20);
  t.add("walkers_max", walkers_max, "most steady walkers crossing the plaza", 0, 20);
  t.add("obstacles_max", obstacles_max, "most trees and benches", 0, 20);
}

namespace {

/// Half-width of the plaza (m): the bounds are |y| <= this.
constexpr double kPlazaHalfWidth = 8.0;
/// Where a starting member's walk across the track ends, on the far side (m).
constexpr double kCrossTo = 2.5;
/// Trees and benches stand at |y| in this band, away from the groups' walks.
constexpr double kFurnitureLo = 5.5, kFurnitureHi = 7.5;

struct GroupSite {
  Vec2 centre;
  double side = -1.0;  // sign of y
};

/// Group centres at least 3 m apart along the track, each on a side of its own.
std::vector<GroupSite> draw_sites(const PlazaGroupParams& p, RandomStream& rng, double L) {
  const int count = draw_int(rng, p.groups_min, p.groups_max);
  std::vector<GroupSite> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 50; ++tries) {
    const double x = draw_between(rng, p.group_x_min, p.group_x_max) * L;
    const double side = draw_chance(rng, 0.5) ? 1.0 : -1.0;
    const double offset = draw_between(rng, p.group_offset_min, p.group_offset_max);
    if (std::any_of(out.begin(), out.end(), [&](const GroupSite& g) { return std::abs(g.centre.x() - x) < 3.0; }))
      continue;
    out.push_back({Vec2(x, side * offset), side});
  }
  return out;
}

/// Member positions within 1.2 m of the centre, 0.7 m apart, on the group's
/// side and clear of the straight line.
std::vector<Vec2> draw_members(const PlazaGroupParams& p, RandomStream& rng, const GroupSite& g) {
  const int size = draw_int(rng, p.group_size_min, p.group_size_max);
  const double off_line = 0.2 + p.common.line_clearance + kPersonRadius + 0.05;
  std::vector<Vec2> out;
  for (int tries = 0; static_cast<int>(out.size()) < size && tries < 100; ++tries) {
    const double r = 1.2 * std::sqrt(rng.uniform01()), a = rng.uniform(0.0, 2.0 * kPi);
    const Vec2 m = g.centre + r * Vec2(std::cos(a), std::sin(a));
    if (m.y() * g.side < off_line) continue;
    if (std::any_of(out.begin(), out.end(), [&](const Vec2& q) { return (q - m).norm() < 0.7; })) continue;
    out.push_back(m);
  }
  return out;
}

/// One group: its members stand, and per trial `starts` of them walk across.
void add_group(const PlazaGroupParams& p, RandomStream& rng, SceneBuilder& b, const GroupSite& g) {
  std::vector<std::string> ids;
  for (const Vec2& m : draw_members(p, rng, g)) {
    StarterSpec s;
    s.position = m;
    s.waypoints = {Vec2(m.x(), -g.side * kCrossTo)};
    s.heading_jitter_deg = p.heading_jitter_max;
    s.trigger_distance = draw_trigger_after_start(rng, m, p.trigger_min, p.trigger_max);
    ids.push_back(b.starter(s));
  }
  const int starts = ids.size() >= 4 && draw_chance(rng, p.starts_two_p) ? 2 : 1;
  b.group(ids, starts);
}

/// Trees and benches in the bands beside the plaza's edges.
void add_furniture(const PlazaGroupParams& p, RandomStream& rng, SceneBuilder& b, double L) {
  const int count = draw_int(rng, 0, p.obstacles_max);
  for (int i = 0; i < count; ++i) {
    const double side = draw_chance(rng, 0.5) ? 1.0 : -1.0;
    const double y_lo = side > 0 ? kFurnitureLo : -kFurnitureHi;
    const auto spot = free_spot(b, rng, Vec2(-2.0, y_lo), Vec2(L + 2.0, y_lo + kFurnitureHi - kFurnitureLo), 1.0);
    if (!spot) continue;
    const Vec2 c = *spot;
    if (draw_chance(rng, 0.5))
      b.tree(c, draw_between(rng, 0.3, 0.5));
    else
      b.bench(c, Vec2(draw_between(rng, 1.5, 2.5), 0.5));
  }
}

/// Half the extent along x of a static footprint (what a walker crossing at
/// constant x must keep clear of).
double half_x(const Shape& s) { return s.kind == Shape::Kind::Box ? s.half_extent.x() : s.radius; }

/// Steady walkers crossing the plaza edge to edge at a constant x that misses
/// every tree and bench, scripted and looping.
void add_walkers(const PlazaGroupParams& p, RandomStream& rng, SceneBuilder& b, double L,
                 const std::vector<Shape>& furniture) {
  const int count = draw_int(rng, p.walkers_min, p.walkers_max);
  const double edge = kPlazaHalfWidth - 0.5;
  for (int i = 0; i < count; ++i) {
    for (int tries = 0; tries < 20; ++tries) {
      const double x = draw_between(rng, 1.5, L - 1.5);
      const double dir = draw_chance(rng, 0.5) ? 1.0 : -1.0;
      const double y0 = draw_between(rng, 1.0, edge) * (draw_chance(rng, 0.5) ? 1.0 : -1.0);
      const bool misses = std::all_of(furniture.begin(), furniture.end(), [&](const Shape& s) {
        return std::abs(s.center.x() - x) >= half_x(s) + kPersonRadius + 0.2;
      });
      if (!misses || b.clearance(Vec2(x, y0)) < 0.3) continue;
      b.walker(Vec2(x, y0), {Vec2(x, dir * edge), Vec2(x, -dir * edge)}, draw_between(rng, 1.0, 1.5), true);
      break;
    }
  }
}

}  // namespace

nlohmann::ordered_json PlazaGroup::draft(RandomStream& rng, const std::string& scene_name) const {
  const PlazaGroupParams& p = params;
  const double L = draw_between(rng, p.common.length_min, p.common.length_max);
  SceneBuilder b(p.common, L);
  b.set_bounds(Vec2(-3.0, -kPlazaHalfWidth), Vec2(L + 3.0, kPlazaHalfWidth));
  const std::vector<GroupSite> sites = draw_sites(p, rng, L);
  for (const auto& g : sites) add_group(p, rng, b, g);
  const size_t people = b.shapes().size();
  add_furniture(p, rng, b, L);
  const std::vector<Shape> furniture(b.shapes().begin() + static_cast<long>(people), b.shapes().end());
  add_walkers(p, rng, b, L, furniture);

  std::ostringstream d;
  d << "Generated plaza_group: a " << round_mm(L) << " m flight across a plaza past " << sites.size()
    << " groups of standing people, some of whom start across the track in each trial, beside steady walkers. "
       "See docs/suite.md.";
  b.set_description(d.str());
  return b.document(scene_name, draw_chance(rng, 0.5));
}

}  // namespace ranav
