#include "suite/occluded_corner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "suite/draw.hpp"
#include "suite/placement.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

void OccludedCornerParams::describe(ParamTable& t) {
  common.describe(t);
  t.add("gate_p", gate_p, "probability of a courtyard gate instead of a side street", 0, 1);
  t.add("face_offset_min", face_offset_min, "track to the building face or wall, lowest (m)", 0.5, 10);
  t.add("face_offset_max", face_offset_max, "track to the building face or wall, highest (m)", 0.5, 10);
  t.add("corner_x_min", corner_x_min, "corner or gate centre, lowest fraction of L", 0.1, 0.9);
  t.add("corner_x_max", corner_x_max, "corner or gate centre, highest fraction of L", 0.1, 0.9);
  t.add("street_width_min", street_width_min, "narrowest side street (m)", 1.5, 10);
  t.add("street_width_max", street_width_max, "widest side street (m)", 1.5, 10);
  t.add("gate_width_min", gate_width_min, "narrowest gate (m)", 0.8, 10);
  t.add("gate_width_max", gate_width_max, "widest gate (m)", 0.8, 10);
  t.add("setback_min", setback_min, "starter's distance behind the face, lowest (m)", 0.3, 10);
  t.add("setback_max", setback_max, "starter's distance behind the face, highest (m)", 0.3, 10);
  t.add("inset_min", inset_min, "side street: starter's distance from the corner, lowest (m)", 0.3, 10);
  t.add("inset_max", inset_max, "side street: starter's distance from the corner, highest (m)", 0.3, 10);
  t.add("trigger_min", trigger_min, "nominal trigger distance, lowest (m)", 0.5, 30);
  t.add("trigger_max", trigger_max, "nominal trigger distance, highest (m)", 0.5, 30);
  t.add("sight_range_min", sight_range_min, "line-of-sight trigger's max_range, lowest (m)", 0.5, 30);
  t.add("sight_range_max", sight_range_max, "line-of-sight trigger's max_range, highest (m)", 0.5, 30);
  t.add("trigger_distance_p", trigger_distance_p, "probability of a distance trigger only", 0, 1);
  t.add("trigger_sight_p", trigger_sight_p, "probability of a line-of-sight trigger only (the rest: both)", 0, 1);
  t.add("heading_jitter_max", heading_jitter_max, "per-trial heading jitter bound (deg)", 0, 45);
  t.add("trees_max", trees_max, "most trees on the far side", 0, 20);
  t.add("standing_max", standing_max, "most standing people on the far side", 0, 20);
  t.add("walkers_max", walkers_max, "most walkers on the far side", 0, 20);
}

nlohmann::ordered_json OccludedCorner::draft(RandomStream& rng, const std::string& scene_name) const {
  const OccludedCornerParams& p = params;
  const double L = draw_between(rng, p.common.length_min, p.common.length_max);
  SceneBuilder b(p.common, L);
  const double x_lo = -3.0, x_hi = L + 3.0;
  const double face = draw_between(rng, p.face_offset_min, p.face_offset_max);
  const double xc = draw_between(rng, p.corner_x_min, p.corner_x_max) * L;
  const double setback = draw_between(rng, p.setback_min, p.setback_max);
  const bool gate = draw_chance(rng, p.gate_p);
  const double pj = p.common.position_jitter;

  StarterSpec s;
  double near_bound = 0.0;
  double opening = 0.0;  // side street or gate width, for the description
  if (!gate) {
    // Two blocks with a side street between them; the starter stands in it
    // just past the first block's corner.
    opening = draw_between(rng, p.street_width_min, p.street_width_max);
    const double depth = 10.0;
    b.building(Vec2((x_lo - 1.0 + xc) / 2.0, -face - depth / 2.0), Vec2(xc - x_lo + 1.0, depth), draw_between(rng, 6, 15));
    b.building(Vec2((xc + opening + x_hi + 1.0) / 2.0, -face - depth / 2.0), Vec2(x_hi + 1.0 - xc - opening, depth),
               draw_between(rng, 6, 15));
    const double inset = draw_between(rng, p.inset_min, std::min(p.inset_max, opening - 0.4));
    s.position = Vec2(xc + inset, -(face + setback));
    const double room = std::min(inset, opening - inset) - kPersonRadius - pj;
    s.heading_jitter_deg = exit_jitter_deg(room, setback, p.heading_jitter_max);
    near_bound = face + setback + 2.0;
  } else {
    // A wall with a gate, a courtyard behind it closed by a building; the
    // starter stands in line with the gate, set back from it.
    opening = draw_between(rng, p.gate_width_min, p.gate_width_max);
    const double thick = 0.3, court = draw_between(rng, 4.0, 6.0);
    const double wall_h = draw_between(rng, 2.0, 3.0);
    b.wall(Vec2((x_lo - 1.0 + xc - opening / 2.0) / 2.0, -face - thick / 2.0), Vec2(xc - opening / 2.0 - x_lo + 1.0, thick), wall_h);
    b.wall(Vec2((xc + opening / 2.0 + x_hi + 1.0) / 2.0, -face - thick / 2.0), Vec2(x_hi + 1.0 - xc - opening / 2.0, thick), wall_h);
    const double back = face + thick + court;
    b.building(Vec2(L / 2.0, -back - 3.0), Vec2(x_hi - x_lo + 2.0, 6.0), draw_between(rng, 6, 15));
    const double offset = draw_between(rng, -1.0, 1.0) * std::max(0.0, opening / 2.0 - kPersonRadius - 0.15) * 0.5;
    s.position = Vec2(xc + offset, -(face + thick + std::min(setback, court - 0.5)));
    const double room = opening / 2.0 - std::abs(offset) - kPersonRadius - pj;
    s.heading_jitter_deg = exit_jitter_deg(room, -s.position.y() - face, p.heading_jitter_max);
    near_bound = back;
  }
  // Across the track to the far side.
  const double y_end = draw_between(rng, 2.5, 3.5);
  s.waypoints = {Vec2(s.position.x(), y_end)};
  const double u = rng.uniform01();
  const bool distance = u < p.trigger_distance_p || u >= p.trigger_distance_p + p.trigger_sight_p;
  const bool sight = u >= p.trigger_distance_p;
  if (distance) s.trigger_distance = draw_trigger(rng, -s.position.y(), p.trigger_min, p.trigger_max);
  if (sight) s.sight_range = draw_between(rng, p.sight_range_min, p.sight_range_max);
  b.starter(s);

  // The far side: a row of buildings, trees, standing people, a walker.
  const double far_face = draw_between(rng, 5.5, 7.5);
  b.building(Vec2(L / 2.0, far_face + 3.0), Vec2(x_hi - x_lo + 2.0, 6.0), draw_between(rng, 6, 15));
  b.set_bounds(Vec2(x_lo, -near_bound), Vec2(x_hi, far_face));
  const int walkers = draw_int(rng, 0, p.walkers_max);
  for (int i = 0; i < walkers; ++i) {
    const double y = far_face - 0.8;
    const bool east = draw_chance(rng, 0.5);
    b.walker(Vec2(draw_between(rng, x_lo + 0.5, x_hi - 0.5), y), {Vec2(east ? x_hi - 0.5 : x_lo + 0.5, y)},
             draw_between(rng, 1.0, 1.5), false);
  }
  // Clear of the starter's walk (its column) and of the walkers' lane.
  auto far_spot = [&](double r) -> std::optional<Vec2> {
    for (int k = 0; k < 20; ++k) {
      auto spot = free_spot(b, rng, Vec2(x_lo + 1.0, 1.5 + r), Vec2(x_hi - 1.0, far_face - 1.4 - r), r + 0.3, 1);
      if (spot && std::abs(spot->x() - s.position.x()) > r + 1.5) return spot;
    }
    return std::nullopt;
  };
  const int trees = draw_int(rng, 0, p.trees_max);
  for (int i = 0; i < trees; ++i) {
    const double r = draw_between(rng, 0.3, 0.5);
    if (auto spot = far_spot(r)) b.tree(*spot, r);
  }
  const int standing = draw_int(rng, 0, p.standing_max);
  for (int i = 0; i < standing; ++i)
    if (auto spot = far_spot(kPersonRadius)) b.standing_person(*spot);

  std::ostringstream d;
  d << "Generated occluded_corner: a " << round_mm(L) << " m flight past "
    << (gate ? "a courtyard wall " : "a building corner ") << round_mm(face) << " m from the track; a person "
    << (gate ? "behind the " : "in the ") << round_mm(opening) << (gate ? " m gate" : " m side street")
    << " steps out across the track on a " << (distance && sight ? "distance or line-of-sight" : distance ? "distance" : "line-of-sight")
    << " trigger. See docs/suite.md.";
  b.set_description(d.str());
  return b.document(scene_name, draw_chance(rng, 0.5));
}

}  // namespace ranav
