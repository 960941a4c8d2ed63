#include "sim/scan_trace.hpp"

#include "perception/obstacle_type_classifier.hpp"
#include "sim/perception_measure.hpp"

namespace ranav {

namespace {

nlohmann::json xy(const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

/// The footprint of `shape` moved to reference point `p` (obstacles only translate).
nlohmann::json shape_json(const Shape& shape, const Vec2& p) {
  switch (shape.kind) {
    case Shape::Kind::Circle: return {{"kind", "circle"}, {"radius", shape.radius}};
    case Shape::Kind::Box: return {{"kind", "box"}, {"half_extent", xy(shape.half_extent)}, {"yaw", shape.yaw}};
    case Shape::Kind::Polygon: {
      nlohmann::json vertices = nlohmann::json::array();
      for (const Vec2& v : shape.vertices) vertices.push_back(xy(v + p - shape.center));
      return {{"kind", "polygon"}, {"vertices", vertices}};
    }
  }
  return nullptr;
}

}  // namespace

nlohmann::json scan_frame_json(long frame, const World& world, const RobotState& state, const Scan& scan,
                               const std::vector<TruthObject>& truth, const Perception* perception) {
  nlohmann::json j;
  j["frame"] = frame;
  j["t"] = scan.t;
  j["step"] = world.step_index();
  j["robot"] = {{"p", xy(state.p)}, {"v", xy(state.v)}};
  j["objects"] = nlohmann::json::array();
  const std::vector<Group>& groups = world.scenario().groups;
  for (const TruthObject& o : truth) {
    const Obstacle& ob = world.obstacle(o.id);
    nlohmann::json obj = {{"index", o.id},
                          {"id", ob.id},
                          {"class", to_string(o.cls)},
                          {"type", to_string(true_obstacle_type(o.cls, o.moving))},
                          {"p", xy(o.p)},
                          {"v", xy(o.v)},
                          {"moving", o.moving},
                          {"height", ob.height},
                          {"shape", shape_json(ob.shape, o.p)}};
    if (ob.behaviour.kind != Behaviour::Kind::Stationary && ob.behaviour.motion.model == Motion::Model::SocialForce)
      obj["motion"] = "social_force";
    if (const Group* g = groups.empty() ? nullptr : group_of(groups, ob.id)) {
      obj["group"] = g->id;
      obj["group_starter"] = is_starter(*g, ob.id);
    }
    j["objects"].push_back(std::move(obj));
  }
  if (!perception) return j;
  j["perceived"] = nlohmann::json::array();
  for (const PerceivedObject& o : perception->objects()) j["perceived"].push_back(to_json(o));
  j["occlusion_corners"] = nlohmann::json::array();
  for (const OcclusionCorner& c : perception->occlusion_corners())
    j["occlusion_corners"].push_back({{"p", xy(c.position)}, {"weight", c.weight}, {"shadow_dir", xy(c.shadow_dir)}});
  return j;
}

void ScanTraceRecorder::on_scan(const World& world, const RobotState& state, const Scan& scan,
                                const std::vector<TruthObject>& truth, const Perception* perception) {
  jsonl_ += scan_frame_json(frames_++, world, state, scan, truth, perception).dump();
  jsonl_ += '\n';
}

}  // namespace ranav
