#include "scenario/generator_block.hpp"

#include <set>

#include "common/params.hpp"

namespace ranav {

void check_generator_block(const Scenario& s, std::vector<SchemaError>& out) {
  const nlohmann::json& g = s.generator;
  if (!g.is_object()) return;
  if (g.contains("base_family") && g.value("family", std::string()) != "static_control")
    out.push_back({"/generator/base_family", "only a static_control scene has a base_family"});
  const auto m = g.find("measures");
  if (m == g.end() || !m->is_object() || !m->contains("starters") || !(*m)["starters"].is_array()) return;
  std::vector<std::string> ids;
  for (const auto& o : s.obstacles) ids.push_back(o.id);
  std::set<std::string> seen;
  const nlohmann::json& starters = (*m)["starters"];
  for (size_t i = 0; i < starters.size(); ++i) {
    const std::string ptr = "/generator/measures/starters/" + std::to_string(i) + "/id";
    const std::string id = starters[i].value("id", std::string());
    const Obstacle* o = nullptr;
    for (const auto& ob : s.obstacles)
      if (ob.id == id) o = &ob;
    if (!o) {
      out.push_back({ptr, "no obstacle '" + id + "'" + did_you_mean_hint(id, ids)});
    } else if (o->behaviour.kind != Behaviour::Kind::SuddenStart) {
      out.push_back({ptr, "obstacle '" + id + "' is not a sudden_start"});
    }
    if (!seen.insert(id).second) out.push_back({ptr, "starter '" + id + "' is measured twice"});
  }
}

}  // namespace ranav
