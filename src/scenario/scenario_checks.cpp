#include "scenario/scenario_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "common/params.hpp"
#include "common/resource_limits.hpp"
#include "scenario/generator_block.hpp"
#include "scenario/randomize.hpp"

namespace ranav {

namespace {

/// Shorter polygon edges are welded away by Box2D (its linear slop is 5 mm).
constexpr double kMinPolygonEdge = 0.01;
/// Turns smaller than this (|cross| of unit edges) count as collinear.
constexpr double kCollinearSine = 1e-9;
/// Did-you-mean suggestions computed per file (each costs a pass over the ids).
constexpr int kMaxHints = 20;

std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string point_text(const Vec2& p) { return "[" + num(p.x()) + ", " + num(p.y()) + "]"; }

void check_inside(const Scenario& s, const Vec2& p, const std::string& ptr,
                  std::vector<SchemaError>& out) {
  const double r = s.robot.radius;
  if (p.x() < s.bounds_min.x() + r || p.x() > s.bounds_max.x() - r ||
      p.y() < s.bounds_min.y() + r || p.y() > s.bounds_max.y() - r)
    out.push_back({ptr, point_text(p) + " is not inside the bounds " + point_text(s.bounds_min) +
                            " to " + point_text(s.bounds_max) + " by the robot radius " + num(r)});
}

/// The robot at `p` must not start inside an obstacle (nor end inside a
/// stationary one): such a trial would be decided before it starts.
void check_clear(const Scenario& s, const Vec2& p, const std::string& ptr, bool stationary_only,
                 std::vector<SchemaError>& out) {
  for (const auto& o : s.obstacles) {
    if (stationary_only && o.behaviour.kind != Behaviour::Kind::Stationary) continue;
    if (o.shape.kind == Shape::Kind::Polygon && !convexity_problem(o.shape.vertices).empty()) continue;
    if (distance_to_footprint(o.shape, p) < s.robot.radius)
      out.push_back({ptr, "the robot (radius " + num(s.robot.radius) + ") at " + point_text(p) +
                              " overlaps obstacle '" + o.id + "'"});
  }
}

/// What check_randomization needs to know about the obstacles, built once.
struct ObstacleIndex {
  std::map<std::string, size_t> by_id;
  std::vector<std::string> ids;
  int hints_left = kMaxHints;
};

void check_randomization(const Scenario& s, size_t i, std::vector<SchemaError>& out,
                         std::map<std::string, size_t>& seen, ObstacleIndex& index) {
  const Randomization& r = s.randomize[i];
  const std::string ptr = "/randomize/" + std::to_string(i);
  auto found = index.by_id.find(r.obstacle);
  if (found == index.by_id.end()) {
    // A hint is linear in the ids: bounded for files with thousands of entries.
    const std::string hint = index.hints_left-- > 0 ? did_you_mean_hint(r.obstacle, index.ids) : "";
    out.push_back({ptr + "/obstacle", "no obstacle has id '" + r.obstacle + "'" + hint});
    return;
  }
  const Obstacle* o = &s.obstacles[found->second];
  const std::string problem = randomization_problem(*o, r.field);
  if (!problem.empty()) {
    out.push_back({ptr + "/field", "'" + r.field + "' does not apply: " + problem});
    return;
  }
  const std::string key = r.obstacle + "/" + r.field;
  auto [it, fresh] = seen.emplace(key, i);
  if (!fresh)
    out.push_back({ptr, "'" + r.field + "' of '" + r.obstacle + "' is already drawn by /randomize/" +
                            std::to_string(it->second)});
  FieldRange range;
  randomizable_field_range(r.field, range);
  const std::string range_text = "[" + num(range.lo) + ", " + num(range.hi) + "]";
  auto outside = [&](double x) { return x < range.lo || x > range.hi; };
  switch (r.dist) {
    case Randomization::Dist::Uniform:
      if (r.a > r.b)
        out.push_back({ptr + "/uniform", "low " + num(r.a) + " is above high " + num(r.b)});
      else if (outside(r.a) || outside(r.b))
        out.push_back({ptr + "/uniform", "[" + num(r.a) + ", " + num(r.b) + "] is not inside the valid range " +
                                             range_text + " of " + r.field});
      break;
    case Randomization::Dist::Normal:
      if (r.b < 0)
        out.push_back({ptr + "/normal/1", "standard deviation " + num(r.b) + " is negative"});
      else if (outside(r.a))
        out.push_back({ptr + "/normal/0", "mean " + num(r.a) + " is outside the valid range " +
                                              range_text + " of " + r.field});
      break;
    case Randomization::Dist::Choice:
      for (size_t k = 0; k < r.choices.size(); ++k)
        if (outside(r.choices[k]))
          out.push_back({ptr + "/choice/" + std::to_string(k),
                         num(r.choices[k]) + " is outside the valid range " + range_text + " of " + r.field});
      break;
  }
}

/// Social-force people are discs: the model's interactions are between circles.
void check_motion(const Obstacle& o, const std::string& ptr, std::vector<SchemaError>& out) {
  const Behaviour& b = o.behaviour;
  if (b.kind == Behaviour::Kind::Stationary || b.motion.model != Motion::Model::SocialForce) return;
  if (o.cls != SemanticClass::Person || o.shape.kind != Shape::Kind::Circle)
    out.push_back({ptr + "/behaviour/motion", "'social_force' needs a person with a circle shape ('" + o.id +
                                                  "' is a " + to_string(o.cls) + ")"});
}

/// Members name sudden-start obstacles, each in one group at most; a group
/// cannot start more members than it has.
void check_groups(const Scenario& s, ObstacleIndex& index, std::vector<SchemaError>& out) {
  std::map<std::string, size_t> group_ids;
  std::map<std::string, std::string> member_at;  // obstacle id -> pointer of its first membership
  for (size_t g = 0; g < s.groups.size(); ++g) {
    const Group& group = s.groups[g];
    const std::string ptr = "/groups/" + std::to_string(g);
    auto [first, fresh] = group_ids.emplace(group.id, g);
    if (!fresh)
      out.push_back({ptr + "/id", "duplicate group id '" + group.id + "' (also /groups/" +
                                      std::to_string(first->second) + ")"});
    for (size_t m = 0; m < group.members.size(); ++m) {
      const std::string& id = group.members[m];
      const std::string mptr = ptr + "/members/" + std::to_string(m);
      auto found = index.by_id.find(id);
      if (found == index.by_id.end()) {
        const std::string hint = index.hints_left-- > 0 ? did_you_mean_hint(id, index.ids) : "";
        out.push_back({mptr, "no obstacle has id '" + id + "'" + hint});
        continue;
      }
      if (s.obstacles[found->second].behaviour.kind != Behaviour::Kind::SuddenStart)
        out.push_back({mptr, "'" + id + "' is not a sudden_start obstacle (a group decides which of its sudden starters start)"});
      auto [at, new_member] = member_at.emplace(id, mptr);
      if (!new_member) out.push_back({mptr, "'" + id + "' is already a member at " + at->second});
    }
    if (group.starts > static_cast<int>(group.members.size()))
      out.push_back({ptr + "/starts", "starts " + std::to_string(group.starts) + " is more than the group's " +
                                          std::to_string(group.members.size()) + " members"});
  }
}

}  // namespace

double distance_to_footprint(const Shape& shape, const Vec2& p) {
  switch (shape.kind) {
    case Shape::Kind::Circle: return std::max(0.0, (p - shape.center).norm() - shape.radius);
    case Shape::Kind::Box: {
      const Vec2 d = p - shape.center;
      const double c = std::cos(shape.yaw), s = std::sin(shape.yaw);
      const Vec2 local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      const Vec2 outside = (local.cwiseAbs() - shape.half_extent).cwiseMax(0.0);
      return outside.norm();
    }
    case Shape::Kind::Polygon: {
      const auto& v = shape.vertices;
      const double orient = signed_area(v) >= 0 ? 1.0 : -1.0;
      bool inside = true;
      double best = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < v.size(); ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % v.size()];
        if (orient * cross2(b - a, p - a) < 0) inside = false;
        const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
        best = std::min(best, (a + t * (b - a) - p).norm());
      }
      return inside ? 0.0 : best;
    }
  }
  return 0.0;
}

double signed_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (size_t i = 0; i < v.size(); ++i) a += cross2(v[i], v[(i + 1) % v.size()]);
  return 0.5 * a;
}

std::string convexity_problem(const std::vector<Vec2>& v) {
  const size_t n = v.size();
  if (n < 3) return "a polygon needs at least 3 vertices";
  for (size_t i = 0; i < n; ++i)
    if ((v[(i + 1) % n] - v[i]).norm() < kMinPolygonEdge)
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
             " are closer than " + num(kMinPolygonEdge) + " m";
  int sign = 0;
  double turning = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e0 = (v[(i + 1) % n] - v[i]).normalized();
    const Vec2 e1 = (v[(i + 2) % n] - v[(i + 1) % n]).normalized();
    const double c = cross2(e0, e1);
    const size_t at = (i + 1) % n;
    if (std::abs(c) < kCollinearSine)
      return "vertex " + std::to_string(at) + " is collinear with its neighbours (or doubles back)";
    const int sg = c > 0 ? 1 : -1;
    if (sign != 0 && sg != sign)
      return "the polygon is not convex (it turns the other way at vertex " + std::to_string(at) + ")";
    sign = sg;
    turning += std::atan2(c, e0.dot(e1));
  }
  // All turns one way but more than one full turn: a star that crosses itself.
  if (std::abs(std::abs(turning) - 2.0 * kPi) > 1e-6)
    return "the polygon crosses itself";
  return "";
}

std::vector<SchemaError> check_scenario_semantics(const Scenario& s) {
  std::vector<SchemaError> out;
  for (const double c : {s.bounds_min.x(), s.bounds_min.y(), s.bounds_max.x(), s.bounds_max.y()})
    if (!(std::abs(c) <= kMaxWorldCoordinate)) {
      out.push_back({"/bounds", "coordinate " + num(c) + " exceeds the limit of +-" + num(kMaxWorldCoordinate) + " m"});
      return out;
    }
  if (!(s.bounds_min.x() < s.bounds_max.x()) || !(s.bounds_min.y() < s.bounds_max.y())) {
    out.push_back({"/bounds", "min " + point_text(s.bounds_min) + " must be below max " +
                                  point_text(s.bounds_max) + " in x and in y"});
  } else {
    check_inside(s, s.robot.start, "/robot/start", out);
    check_inside(s, s.robot.goal, "/robot/goal", out);
  }
  check_clear(s, s.robot.start, "/robot/start", false, out);
  check_clear(s, s.robot.goal, "/robot/goal", true, out);
  if (s.sensor.resolution_deg > s.sensor.fov_deg)
    out.push_back({"/sensor/resolution_deg", "is larger than fov_deg " + num(s.sensor.fov_deg)});

  std::map<std::string, size_t> first_index;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const std::string ptr = "/obstacles/" + std::to_string(i);
    auto [it, fresh] = first_index.emplace(o.id, i);
    if (!fresh)
      out.push_back({ptr + "/id", "duplicate id '" + o.id + "' (also /obstacles/" +
                                      std::to_string(it->second) + ")"});
    if (o.shape.kind == Shape::Kind::Polygon) {
      const std::string p = convexity_problem(o.shape.vertices);
      if (!p.empty()) out.push_back({ptr + "/shape/vertices", p});
    }
    check_motion(o, ptr, out);
    const Behaviour& b = o.behaviour;
    if (b.kind != Behaviour::Kind::Stationary && b.motion.end == Motion::End::Loop &&
        b.motion.waypoints.empty())
      out.push_back({ptr + "/behaviour/end", "'loop' needs waypoints (a heading has no end)"});
  }
  ObstacleIndex index;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    index.by_id.emplace(s.obstacles[i].id, i);
    index.ids.push_back(s.obstacles[i].id);
  }
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < s.randomize.size(); ++i) check_randomization(s, i, out, seen, index);
  check_groups(s, index, out);
  check_generator_block(s, out);
  return out;
}

}  // namespace ranav
