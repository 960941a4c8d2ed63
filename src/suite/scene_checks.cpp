#include "suite/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "search/astar.hpp"
#include "scenario/scenario_checks.hpp"

namespace ranav {

namespace {

/// Spacing of the points at which segments are tested against footprints (m).
constexpr double kSampleStep = 0.02;

bool is_mover(const Obstacle& o) { return o.behaviour.kind != Behaviour::Kind::Stationary; }

/// Calls f(p) at points every kSampleStep along the polyline; stops when f returns false.
template <class F>
bool along(const std::vector<Vec2>& poly, F f) {
  if (poly.size() == 1) return f(poly[0]);
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    const Vec2 d = poly[i + 1] - poly[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / kSampleStep)));
    for (int k = 0; k <= n; ++k)
      if (!f(poly[i] + d * (static_cast<double>(k) / n))) return false;
  }
  return true;
}

/// The [lo, hi] of a uniform or choice randomisation of `field` on `id` (0, 0 when none).
std::pair<double, double> jitter_range(const Scenario& s, const std::string& id, const std::string& field) {
  for (const auto& r : s.randomize) {
    if (r.obstacle != id || r.field != field) continue;
    if (r.dist == Randomization::Dist::Uniform) return {r.a, r.b};
    if (r.dist == Randomization::Dist::Choice && !r.choices.empty())
      return {*std::min_element(r.choices.begin(), r.choices.end()), *std::max_element(r.choices.begin(), r.choices.end())};
    return {r.a - 3.0 * r.b, r.a + 3.0 * r.b};  // normal: three standard deviations
  }
  return {0.0, 0.0};
}

std::string text(const Vec2& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

std::string check_line(const Scenario& s, double line_clearance) {
  const std::vector<Vec2> line{s.robot.start, s.robot.goal};
  const double need = s.robot.radius + line_clearance;
  for (const auto& o : s.obstacles) {
    bool ok = along(line, [&](const Vec2& p) { return distance_to_footprint(o.shape, p) >= need; });
    if (!ok) return "obstacle '" + o.id + "' is within " + std::to_string(need) + " m of the start-goal segment";
  }
  return {};
}

std::string check_movers(const Scenario& s) {
  const double near = s.robot.radius + kStartGoalMargin;
  for (const auto& o : s.obstacles) {
    if (!is_mover(o)) continue;
    if (o.behaviour.motion.waypoints.empty()) return "mover '" + o.id + "' has no waypoints";
    const double r = o.shape.kind == Shape::Kind::Circle ? o.shape.radius : 0.0;
    for (const auto& path : path_variants(s, o)) {
      std::string why;
      along(path, [&](const Vec2& p) {
        if (p.x() - r < s.bounds_min.x() || p.x() + r > s.bounds_max.x() || p.y() - r < s.bounds_min.y() ||
            p.y() + r > s.bounds_max.y())
          why = "leaves the bounds at " + text(p);
        else if ((p - s.robot.start).norm() < near + r || (p - s.robot.goal).norm() < near + r)
          why = "passes within " + std::to_string(near + r) + " m of the start or goal at " + text(p);
        for (const auto& q : s.obstacles)
          if (why.empty() && !is_mover(q) && distance_to_footprint(q.shape, p) < r)
            why = "walks into '" + q.id + "' at " + text(p);
        return why.empty();
      });
      if (!why.empty()) return "the path of '" + o.id + "' " + why;
    }
  }
  return {};
}

}  // namespace

Grid2D<uint8_t> static_map(const Scenario& s, double resolution) {
  const Vec2 size = s.bounds_max - s.bounds_min;
  Grid2D<uint8_t> grid(static_cast<int>(std::ceil(size.x() / resolution)),
                       static_cast<int>(std::ceil(size.y() / resolution)), resolution, s.bounds_min, 0);
  for (const auto& o : s.obstacles) {
    if (o.behaviour.kind == Behaviour::Kind::Dynamic) continue;
    for (size_t i = 0; i < grid.size(); ++i)
      if (distance_to_footprint(o.shape, grid.cell_center(grid.cell_of(i))) < s.robot.radius) grid.at_index(i) = 1;
  }
  return grid;
}

bool static_path_exists(const Scenario& s) {
  const Grid2D<uint8_t> grid = static_map(s);
  const GridPath path = astar_search(grid, grid.world_to_cell(s.robot.start), grid.world_to_cell(s.robot.goal));
  return path.status == SearchStatus::Found;
}

std::vector<PathVariant> path_variants(const Scenario& s, const Obstacle& o) {
  std::vector<Vec2> base{o.shape.center};
  for (const auto& w : o.behaviour.motion.waypoints) base.push_back(w);
  const auto [h_lo, h_hi] = jitter_range(s, o.id, "heading_jitter_deg");
  const auto [j_lo, j_hi] = jitter_range(s, o.id, "position_jitter");
  const double j = std::max(std::abs(j_lo), std::abs(j_hi));
  std::vector<double> headings{0.0};
  if (h_hi > h_lo) {
    headings.clear();
    for (int k = 0; k < 5; ++k) headings.push_back(deg2rad(h_lo + (h_hi - h_lo) * k / 4.0));
  }
  std::vector<Vec2> shifts{Vec2::Zero()};
  if (j > 0.0) shifts = {Vec2(-j, -j), Vec2(-j, j), Vec2(j, -j), Vec2(j, j)};
  std::vector<PathVariant> out;
  for (const double a : headings)
    for (const Vec2& d : shifts) {
      PathVariant v;
      const double ca = std::cos(a), sa = std::sin(a);
      for (const Vec2& p : base) {
        const Vec2 q = p - base[0];
        v.push_back(base[0] + d + Vec2(ca * q.x() - sa * q.y(), sa * q.x() + ca * q.y()));
      }
      out.push_back(std::move(v));
    }
  return out;
}

std::string scene_check_failure(const Scenario& s, double line_clearance) {
  if (!static_path_exists(s)) return "no path from start to goal on the static map";
  if (std::string why = check_line(s, line_clearance); !why.empty()) return why;
  return check_movers(s);
}

}  // namespace ranav
