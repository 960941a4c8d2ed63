#include "suite/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenario/scenario_checks.hpp"

namespace ranav {

using ojson = nlohmann::ordered_json;

double round_mm(double x) {
  const double r = std::round(x * 1000.0) / 1000.0;
  return r == 0.0 ? 0.0 : r;  // no "-0.0" in the files
}

namespace {

ojson point(const Vec2& p, bool mirror) { return ojson::array({round_mm(p.x()), round_mm(mirror ? -p.y() : p.y())}); }

Shape box_shape(const Vec2& center, const Vec2& size) {
  Shape s;
  s.kind = Shape::Kind::Box;
  s.center = center;
  s.half_extent = size / 2.0;
  return s;
}

Shape circle_shape(const Vec2& center, double radius) {
  Shape s;
  s.kind = Shape::Kind::Circle;
  s.center = center;
  s.radius = radius;
  return s;
}

ojson uniform_entry(const std::string& id, const char* field, double lo, double hi) {
  return ojson{{"obstacle", id}, {"field", field}, {"uniform", ojson::array({round_mm(lo), round_mm(hi)})}};
}

}  // namespace

SceneBuilder::SceneBuilder(const CommonSceneParams& common, double length)
    : common_(common), length_(length), bounds_lo_(-3.0, -8.0), bounds_hi_(length + 3.0, 8.0) {}

void SceneBuilder::set_bounds(const Vec2& lo, const Vec2& hi) {
  bounds_lo_ = lo;
  bounds_hi_ = hi;
}

std::string SceneBuilder::next_id(const std::string& prefix) {
  auto it = std::find_if(counters_.begin(), counters_.end(), [&](const auto& c) { return c.first == prefix; });
  if (it == counters_.end()) {
    counters_.emplace_back(prefix, 0);
    it = counters_.end() - 1;
  }
  return prefix + "_" + std::to_string(++it->second);
}

std::string SceneBuilder::add(const std::string& prefix, Entry entry) {
  entry.id = next_id(prefix);
  shapes_.push_back(entry.shape);
  entries_.push_back(std::move(entry));
  return entries_.back().id;
}

std::string SceneBuilder::add_static(const std::string& prefix, const std::string& cls, Shape shape, double height) {
  Entry e;
  e.cls = cls;
  e.shape = std::move(shape);
  e.height = height;
  return add(prefix, std::move(e));
}

std::string SceneBuilder::building(const Vec2& center, const Vec2& size, double height) {
  return add_static("building", "building", box_shape(center, size), height);
}

std::string SceneBuilder::wall(const Vec2& center, const Vec2& size, double height) {
  return add_static("wall", "wall", box_shape(center, size), height);
}

std::string SceneBuilder::vehicle(const Vec2& center, const Vec2& size) {
  return add_static("car", "vehicle", box_shape(center, size), 1.5);
}

std::string SceneBuilder::tree(const Vec2& center, double radius) {
  return add_static("tree", "tree", circle_shape(center, radius), 5.0);
}

std::string SceneBuilder::bench(const Vec2& center, const Vec2& size) {
  return add_static("bench", "unknown", box_shape(center, size), 0.5);
}

std::string SceneBuilder::standing_person(const Vec2& p) {
  return add_static("person", "person", circle_shape(p, kPersonRadius), kPersonHeight);
}

std::string SceneBuilder::walker(const Vec2& p, const std::vector<Vec2>& waypoints, double speed, bool loop,
                                 WalkerMotion motion) {
  Entry e;
  e.cls = "person";
  e.shape = circle_shape(p, kPersonRadius);
  e.height = kPersonHeight;
  e.kind = Entry::Kind::Walker;
  e.waypoints = waypoints;
  e.speed = speed;
  e.loop = loop;
  e.motion = motion;
  return add("walker", std::move(e));
}

std::string SceneBuilder::starter(const StarterSpec& spec) {
  Entry e;
  e.cls = "person";
  e.shape = circle_shape(spec.position, kPersonRadius);
  e.height = kPersonHeight;
  e.kind = Entry::Kind::Starter;
  e.waypoints = spec.waypoints;
  e.speed = (common_.speed_min + common_.speed_max) / 2.0;
  e.trigger_distance = spec.trigger_distance;
  e.sight_range = spec.sight_range;
  e.motion.social_force = spec.social_force;
  const std::string id = add("starter", std::move(e));
  // The file's values are the middles of the per-trial ranges (the
  // difficulty measures are computed at them).
  randomize_.push_back(uniform_entry(id, "speed", common_.speed_min, common_.speed_max));
  if (common_.start_delay_max > 0.0)
    randomize_.push_back(uniform_entry(id, "start_delay", 0.0, common_.start_delay_max));
  if (common_.position_jitter > 0.0)
    randomize_.push_back(uniform_entry(id, "position_jitter", -common_.position_jitter, common_.position_jitter));
  if (spec.trigger_distance >= 0.0 && common_.trigger_jitter > 0.0)
    randomize_.push_back(uniform_entry(id, "trigger_distance",
                                       std::max(0.0, spec.trigger_distance - common_.trigger_jitter),
                                       spec.trigger_distance + common_.trigger_jitter));
  if (spec.heading_jitter_deg > 0.0)
    randomize_.push_back(uniform_entry(id, "heading_jitter_deg", -spec.heading_jitter_deg, spec.heading_jitter_deg));
  return id;
}

void SceneBuilder::group(const std::vector<std::string>& members, int starts) {
  groups_.push_back({"group_" + std::to_string(groups_.size() + 1), members, starts});
}

double SceneBuilder::clearance(const Vec2& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes_) d = std::min(d, distance_to_footprint(s, p));
  return d;
}

ojson SceneBuilder::obstacle_json(const Entry& e, bool mirror) const {
  ojson shape;
  if (e.shape.kind == Shape::Kind::Box) {
    shape = ojson{{"type", "box"}, {"center", point(e.shape.center, mirror)},
                  {"size", ojson::array({round_mm(2 * e.shape.half_extent.x()), round_mm(2 * e.shape.half_extent.y())})}};
  } else {
    shape = ojson{{"type", "circle"}, {"center", point(e.shape.center, mirror)}, {"radius", round_mm(e.shape.radius)}};
  }
  ojson o{{"id", e.id}, {"class", e.cls}, {"shape", shape}, {"height", round_mm(e.height)}};
  if (e.kind == Entry::Kind::Stationary) return o;
  ojson wps = ojson::array();
  for (const auto& w : e.waypoints) wps.push_back(point(w, mirror));
  ojson b{{"type", e.kind == Entry::Kind::Walker ? "dynamic" : "sudden_start"}};
  if (e.motion.social_force) b["motion"] = "social_force";
  b["waypoints"] = wps;
  b["speed"] = round_mm(e.speed);
  b["end"] = e.loop ? "loop" : "stop";
  if (e.motion.avoid_robot) b["social_force"] = {{"avoid_robot", true}};
  if (e.kind == Entry::Kind::Starter) {
    ojson triggers = ojson::array();
    if (e.trigger_distance >= 0.0) triggers.push_back({{"type", "distance"}, {"distance", round_mm(e.trigger_distance)}});
    if (e.sight_range > 0.0) triggers.push_back({{"type", "line_of_sight"}, {"max_range", round_mm(e.sight_range)}});
    b["triggers"] = triggers;
  }
  o["behaviour"] = b;
  return o;
}

ojson SceneBuilder::document(const std::string& name, bool mirror) const {
  ojson doc;
  doc["$schema"] = "../schema.json";
  doc["version"] = 1;
  doc["name"] = name;
  doc["description"] = description_;
  const double ylo = mirror ? -bounds_hi_.y() : bounds_lo_.y();
  const double yhi = mirror ? -bounds_lo_.y() : bounds_hi_.y();
  doc["bounds"] = {{"min", ojson::array({round_mm(bounds_lo_.x()), round_mm(ylo)})},
                   {"max", ojson::array({round_mm(bounds_hi_.x()), round_mm(yhi)})}};
  doc["step_s"] = 0.01;
  doc["robot"] = {{"start", ojson::array({0, 0})}, {"goal", ojson::array({round_mm(length_), 0})},
                  {"radius", 0.2}, {"v_max", 2.0}, {"a_max", 3.0}, {"altitude", 1.0}};
  doc["sensor"] = {{"range", round_mm(common_.sensor_range)}, {"fov_deg", 360}, {"resolution_deg", 0.5},
                   {"rate_hz", 10}, {"range_noise", 0.0}};
  doc["trials"] = {{"count", common_.trials}, {"timeout_s", round_mm(common_.timeout_s)}, {"goal_tolerance", 0.3}};
  doc["obstacles"] = ojson::array();
  for (const auto& e : entries_) doc["obstacles"].push_back(obstacle_json(e, mirror));
  doc["randomize"] = randomize_;
  if (groups_.empty()) return doc;
  doc["groups"] = ojson::array();
  for (const auto& g : groups_) doc["groups"].push_back({{"id", g.id}, {"members", g.members}, {"starts", g.starts}});
  return doc;
}

}  // namespace ranav
