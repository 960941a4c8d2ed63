#include "suite/difficulty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/flight_quality.hpp"
#include "world/world.hpp"

namespace ranav {

void DifficultyParams::describe(ParamTable& t) {
  t.add("reaction_time_s", reaction_time_s, "reaction time of D_react (s)", 0, 10);
  t.add("corridor_m", corridor_m, "half-width of the density corridor (m)", 0.1, 100);
  t.add("step_m", step_m, "spacing of the robot positions along the line (m)", 0.001, 1);
}

double reaction_distance(double v_max, double a_max, double reaction_time_s, double radii) {
  return v_max * reaction_time_s + v_max * v_max / (2.0 * a_max) + radii;
}

std::string SceneDifficulty::margin_band() const {
  if (!min_reaction_margin_m) return "none";
  if (*min_reaction_margin_m < 0.0) return "negative";
  return *min_reaction_margin_m < 1.5 ? "short" : "long";
}

nlohmann::ordered_json SceneDifficulty::to_json() const {
  nlohmann::ordered_json st = nlohmann::ordered_json::array();
  auto r = [](double x) { return std::round(x * 1000.0) / 1000.0; };
  for (const auto& m : starters)
    st.push_back({{"id", m.id},
                  {"lateral_offset_m", r(m.lateral_offset_m)},
                  {"trigger_at_m", r(m.trigger_at_m)},
                  {"crossing_at_m", r(m.crossing_at_m)},
                  {"reaction_margin_m", r(m.reaction_margin_m)},
                  {"visible_before_trigger_s", r(m.visible_before_trigger_s)},
                  {"hidden_at_trigger", m.hidden_at_trigger}});
  nlohmann::ordered_json j{{"starters", st}, {"people_density_per_100m2", r(people_density_per_100m2)}};
  j["min_reaction_margin_m"] = min_reaction_margin_m ? nlohmann::ordered_json(r(*min_reaction_margin_m)) : nullptr;
  j["min_lateral_offset_m"] = min_lateral_offset_m ? nlohmann::ordered_json(r(*min_lateral_offset_m)) : nullptr;
  j["margin_band"] = margin_band();
  return j;
}

namespace {

/// The straight line in the track frame: along-track s and signed lateral offset.
struct Track {
  Vec2 start, u;
  double length;
  double along(const Vec2& p) const { return (p - start).dot(u); }
  double lateral(const Vec2& p) const { return cross2(u, p - start); }
  Vec2 at(double s) const { return start + s * u; }
};

/// Where the path of `o` first enters the band |lateral| <= band (sampled
/// every 2 cm), or its closest approach to the line.
double crossing_along(const Track& tr, const Obstacle& o, double band) {
  std::vector<Vec2> poly{o.shape.center};
  for (const auto& w : o.behaviour.motion.waypoints) poly.push_back(w);
  double best = std::numeric_limits<double>::infinity(), best_s = tr.along(o.shape.center);
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    const Vec2 d = poly[i + 1] - poly[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.02)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = poly[i] + d * (static_cast<double>(k) / n);
      const double lat = std::abs(tr.lateral(p));
      if (lat <= band) return tr.along(p);
      if (lat < best) best = lat, best_s = tr.along(p);
    }
  }
  return best_s;
}

StarterMeasure measure_starter(const Scenario& s, const World& world, const Track& tr, int index,
                               const DifficultyParams& prm) {
  const Obstacle& o = s.obstacles[static_cast<size_t>(index)];
  const Vec2 c = o.shape.center;
  StarterMeasure m;
  m.id = o.id;
  m.lateral_offset_m = std::abs(tr.lateral(c));
  const double radius = o.shape.kind == Shape::Kind::Circle ? o.shape.radius : 0.0;
  m.crossing_at_m = crossing_along(tr, o, s.robot.radius + radius);
  const int n = static_cast<int>(std::floor(tr.length / prm.step_m));
  double visible_s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double along = k * prm.step_m;
    const Vec2 p = tr.at(along);
    const double t = min_flight_time(along, s.robot.v_max, s.robot.a_max);
    const double range = (p - c).norm();
    bool sight_known = false, sight = false;
    auto in_sight = [&] {
      if (!sight_known) sight = world.line_of_sight(c, p, index), sight_known = true;
      return sight;
    };
    bool fired = false;
    for (const auto& trg : o.behaviour.triggers) {
      if (trg.kind == Trigger::Kind::Distance) fired = fired || range <= trg.distance;
      if (trg.kind == Trigger::Kind::Time) fired = fired || t >= trg.time;
      if (trg.kind == Trigger::Kind::LineOfSight) fired = fired || (range <= trg.max_range && in_sight());
    }
    const bool visible = range <= s.sensor.range && in_sight();
    if (fired) {
      m.triggers = true;
      m.trigger_at_m = along;
      m.hidden_at_trigger = !visible;
      m.visible_before_trigger_s = visible_s;
      break;
    }
    if (visible) visible_s += min_flight_time(along + prm.step_m, s.robot.v_max, s.robot.a_max) - t;
  }
  m.reaction_margin_m = m.crossing_at_m - m.trigger_at_m -
                        reaction_distance(s.robot.v_max, s.robot.a_max, prm.reaction_time_s, s.robot.radius + radius);
  return m;
}

}  // namespace

SceneDifficulty measure_difficulty(const Scenario& s, const DifficultyParams& prm) {
  SceneDifficulty d;
  const Vec2 line = s.robot.goal - s.robot.start;
  const Track tr{s.robot.start, line / line.norm(), line.norm()};
  const World world(s);
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    if (s.obstacles[i].behaviour.kind != Behaviour::Kind::SuddenStart) continue;
    d.starters.push_back(measure_starter(s, world, tr, static_cast<int>(i), prm));
    const StarterMeasure& m = d.starters.back();
    if (!m.triggers) continue;
    d.min_reaction_margin_m = std::min(d.min_reaction_margin_m.value_or(m.reaction_margin_m), m.reaction_margin_m);
    d.min_lateral_offset_m = std::min(d.min_lateral_offset_m.value_or(m.lateral_offset_m), m.lateral_offset_m);
  }
  int near = 0;
  for (const auto& o : s.obstacles) {
    if (o.cls != SemanticClass::Person) continue;
    const double along = std::clamp(tr.along(o.shape.center), 0.0, tr.length);
    if ((o.shape.center - tr.at(along)).norm() <= prm.corridor_m) ++near;
  }
  const double area = 2.0 * prm.corridor_m * tr.length + kPi * prm.corridor_m * prm.corridor_m;
  d.people_density_per_100m2 = 100.0 * near / area;
  return d;
}

std::string trigger_check_failure(const SceneDifficulty& d) {
  for (const auto& m : d.starters) {
    if (!m.triggers) return "starter '" + m.id + "' never triggers for a robot on the straight line";
    if (!(m.trigger_at_m > 0.0)) return "starter '" + m.id + "' triggers before the robot leaves the start";
    if (!(m.trigger_at_m < m.crossing_at_m))
      return "starter '" + m.id + "' triggers only after the robot passed its crossing";
  }
  return {};
}

std::string blind_band(double blind_success) {
  if (blind_success < 0.3) return "hard";
  return blind_success < 0.7 ? "medium" : "easy";
}

}  // namespace ranav
