#include "suite/street_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "suite/draw.hpp"
#include "suite/placement.hpp"
#include "suite/scene_builder.hpp"

namespace ranav {

void StreetCrossingParams::describe(ParamTable& t) {
  common.describe(t);
  t.add("kerb_offset_min", kerb_offset_min, "track to the near cars' street-side faces, lowest (m)", 0.5, 10);
  t.add("kerb_offset_max", kerb_offset_max, "track to the near cars' street-side faces, highest (m)", 0.5, 10);
  t.add("far_offset_min", far_offset_min, "track to the far kerb, lowest (m)", 0.8, 10);
  t.add("far_offset_max", far_offset_max, "track to the far kerb, highest (m)", 0.8, 10);
  t.add("both_kerbs_p", both_kerbs_p, "probability of parked cars along the far kerb too", 0, 1);
  t.add("gap_min", gap_min, "narrowest gap between parked cars (m)", 0.1, 20);
  t.add("gap_max", gap_max, "widest gap between parked cars (m)", 0.1, 20);
  t.add("starter_gap_min", starter_gap_min, "narrowest gap the starter stands in (m)", 0.6, 10);
  t.add("starter_gap_max", starter_gap_max, "widest gap the starter stands in (m)", 0.6, 10);
  t.add("starter_x_min", starter_x_min, "starter's gap centre, lowest fraction of L", 0.1, 0.95);
  t.add("starter_x_max", starter_x_max, "starter's gap centre, highest fraction of L", 0.1, 0.95);
  t.add("starter_depth_min", starter_depth_min, "how far into the gap the starter stands, lowest fraction of the car width", 0, 1);
  t.add("starter_depth_max", starter_depth_max, "how far into the gap the starter stands, highest fraction of the car width", 0, 1);
  t.add("trigger_min", trigger_min, "nominal trigger distance, lowest (m)", 0.5, 30);
  t.add("trigger_max", trigger_max, "nominal trigger distance, highest (m)", 0.5, 30);
  t.add("heading_jitter_max", heading_jitter_max, "per-trial heading jitter bound (deg)", 0, 45);
  t.add("second_starter_p", second_starter_p, "probability of a second starter in another gap", 0, 1);
  t.add("pavement_min", pavement_min, "narrowest pavement (m)", 1.5, 10);
  t.add("pavement_max", pavement_max, "widest pavement (m)", 1.5, 10);
  t.add("trees_max", trees_max, "most pavement trees", 0, 20);
  t.add("standing_max", standing_max, "most standing people on the pavements", 0, 20);
  t.add("walkers_max", walkers_max, "most walkers along the pavements", 0, 20);
}

namespace {

/// A row of buildings along x from x0 to x1 between y = ya and y = yb,
/// split into blocks by 1-2 m alleys.
void building_row(SceneBuilder& b, RandomStream& rng, double x0, double x1, double ya, double yb) {
  double x = x0;
  while (x < x1) {
    const double w = std::min(draw_between(rng, 6.0, 12.0), x1 - x);
    b.building(Vec2(x + w / 2.0, (ya + yb) / 2.0), Vec2(w, std::abs(yb - ya)), draw_between(rng, 6.0, 15.0));
    x += w + draw_between(rng, 1.0, 2.0);
  }
}

/// A starter standing in `gap` at depth `depth` (fraction of the car width)
/// behind the car faces at y = -kerb, walking across to y = `y_end`.
StarterSpec gap_starter(const StreetCrossingParams& p, RandomStream& rng, const CarGap& gap, double kerb,
                        double depth, double y_end) {
  StarterSpec s;
  const double behind = kPersonRadius + depth * (kCarSize.y() - 2.0 * kPersonRadius);
  s.position = Vec2(gap.x, -(kerb + behind));
  s.waypoints = {Vec2(gap.x, y_end)};
  s.trigger_distance = draw_trigger(rng, kerb + behind, p.trigger_min, p.trigger_max);
  // Leaving the gap must not clip a car: sideways room over the depth walked in it.
  s.heading_jitter_deg = exit_jitter_deg(gap.width / 2.0 - kPersonRadius - p.common.position_jitter, behind,
                                         p.heading_jitter_max);
  return s;
}

}  // namespace

nlohmann::ordered_json StreetCrossing::draft(RandomStream& rng, const std::string& scene_name) const {
  const StreetCrossingParams& p = params;
  const double L = draw_between(rng, p.common.length_min, p.common.length_max);
  SceneBuilder b(p.common, L);
  const double x_lo = -3.0, x_hi = L + 3.0;

  // Near kerb: cars on both sides of the starter's gap.
  const double kerb = draw_between(rng, p.kerb_offset_min, p.kerb_offset_max);
  const double car_y = -(kerb + kCarSize.y() / 2.0);
  const CarGap gap{draw_between(rng, p.starter_x_min, p.starter_x_max) * L,
                   draw_between(rng, p.starter_gap_min, p.starter_gap_max)};
  std::vector<CarGap> gaps = park_cars(b, rng, car_y, gap.x - gap.width / 2.0, x_lo, -1, p.gap_min, p.gap_max);
  const std::vector<CarGap> right = park_cars(b, rng, car_y, gap.x + gap.width / 2.0, x_hi, +1, p.gap_min, p.gap_max);
  gaps.insert(gaps.end(), right.begin(), right.end());

  // Far kerb, then the pavements and façades.
  const double far = draw_between(rng, p.far_offset_min, p.far_offset_max);
  const bool both = draw_chance(rng, p.both_kerbs_p);
  if (both) park_cars(b, rng, far + kCarSize.y() / 2.0, x_lo + draw_between(rng, 0.0, 3.0), x_hi, +1, p.gap_min, p.gap_max);
  const double near_kerb_back = kerb + kCarSize.y();
  const double far_kerb_back = far + (both ? kCarSize.y() : 0.0);
  const double near_pave = draw_between(rng, p.pavement_min, p.pavement_max);
  const double far_pave = draw_between(rng, p.pavement_min, p.pavement_max);
  const double near_face = near_kerb_back + near_pave, far_face = far_kerb_back + far_pave;
  building_row(b, rng, x_lo - 1.0, x_hi + 1.0, -near_face, -near_face - 5.0);
  building_row(b, rng, x_lo - 1.0, x_hi + 1.0, far_face, far_face + 5.0);
  b.set_bounds(Vec2(x_lo, -near_face), Vec2(x_hi, far_face));

  // The starter crosses the street and stops at the far kerb (or short of
  // the cars parked there), out of the far pavement's walkers' lane.
  const double y_end = far - 0.35;
  b.starter(gap_starter(p, rng, gap, kerb, draw_between(rng, p.starter_depth_min, p.starter_depth_max), y_end));
  int starters = 1;
  if (draw_chance(rng, p.second_starter_p)) {
    std::vector<CarGap> options;
    for (const auto& g : gaps)
      if (g.width >= p.starter_gap_min && std::abs(g.x - gap.x) >= 3.0 && g.x > 0.2 * L && g.x < 0.9 * L)
        options.push_back(g);
    if (!options.empty()) {
      const CarGap& g2 = options[rng.index(options.size())];
      b.starter(gap_starter(p, rng, g2, kerb, draw_between(rng, p.starter_depth_min, p.starter_depth_max), y_end));
      ++starters;
    }
  }

  // Pavement life: walkers on the street-side lane, trees and standing
  // people on the façade side, so that walkers pass them.
  const int walkers = draw_int(rng, 0, p.walkers_max);
  for (int i = 0; i < walkers; ++i) {
    const bool near_side = draw_chance(rng, 0.5);
    const double y = near_side ? -(near_kerb_back + 0.6) : far_kerb_back + 0.6;
    const bool east = draw_chance(rng, 0.5);
    const double x0 = draw_between(rng, x_lo + 0.5, x_hi - 0.5);
    b.walker(Vec2(x0, y), {Vec2(east ? x_hi - 0.5 : x_lo + 0.5, y)}, draw_between(rng, 1.0, 1.5), false);
  }
  // Façade side of a pavement, clear of the walkers' lane (0.6 m from the kerb).
  auto pavement_spot = [&](double r) -> std::optional<Vec2> {
    const bool near_side = draw_chance(rng, 0.5);
    const double kerb_back = near_side ? near_kerb_back : far_kerb_back;
    const double face = near_side ? near_face : far_face;
    const double off = std::max(face - 0.3 - r, kerb_back + 0.6 + kPersonRadius + 0.1 + r);
    if (off + r > face - 0.05) return std::nullopt;
    const double y = near_side ? -off : off;
    return free_spot(b, rng, Vec2(x_lo + 1.0, y), Vec2(x_hi - 1.0, y), r + 0.3);
  };
  const int trees = draw_int(rng, 0, p.trees_max);
  for (int i = 0; i < trees; ++i) {
    const double r = draw_between(rng, 0.3, 0.5);
    if (auto spot = pavement_spot(r)) b.tree(*spot, r);
  }
  const int standing = draw_int(rng, 0, p.standing_max);
  for (int i = 0; i < standing; ++i)
    if (auto spot = pavement_spot(kPersonRadius)) b.standing_person(*spot);

  std::ostringstream d;
  d << "Generated street_crossing: a " << round_mm(L) << " m street, parked cars " << round_mm(kerb)
    << " m from the track" << (both ? " on both kerbs" : " on one kerb") << "; " << starters
    << (starters == 1 ? " person" : " people") << " hidden between parked cars cross"
    << (starters == 1 ? "es" : "") << " when the robot comes near. See docs/suite.md.";
  b.set_description(d.str());
  return b.document(scene_name, draw_chance(rng, 0.5));
}

}  // namespace ranav
