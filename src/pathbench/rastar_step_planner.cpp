#include "pathbench/rastar_step_planner.hpp"

#include "common/error.hpp"

namespace ranav {
namespace {

SemanticClass class_named(const std::string& name) {
  SemanticClass c;
  if (!semantic_class_from_string(name, c)) throw InputError("pathbench: unknown semantic class '" + name + "'");
  return c;
}

bool same_source(const RiskSource& a, const RiskSource& b) {
  return a.position == b.position && a.half_extent == b.half_extent && a.velocity == b.velocity &&
         a.type == b.type && a.cls == b.cls && a.yaw == b.yaw;
}

}  // namespace

RiskSource block_risk_source(const MovableObstacle& o, const PathBenchParams& params) {
  RiskSource s;
  s.position = o.center();
  s.half_extent = o.half_extent();
  s.cls = class_named(params.movable_class);
  s.type = o.moving ? ObstacleType::II_Moving : ObstacleType::III_TemporarilyStatic;
  s.velocity = o.moving ? o.velocity : Vec2::Zero();
  return s;
}

std::vector<RiskSource> path_map_risk_sources(const PathMap& map, const std::vector<MovableObstacle>& movable,
                                              const PathBenchParams& params) {
  std::vector<RiskSource> out;
  const SemanticClass cls = class_named(params.static_class);
  const Grid2D<uint8_t>& g = map.static_cells;
  for (size_t i = 0; i < g.size(); ++i) {
    if (!g.at_index(i)) continue;
    RiskSource s;
    s.position = unit_cell_center(g.cell_of(i));
    s.half_extent = Vec2(0.5, 0.5);
    s.cls = cls;
    s.type = ObstacleType::I_Static;
    out.push_back(s);
  }
  for (const MovableObstacle& o : movable) out.push_back(block_risk_source(o, params));
  return out;
}

RiskGridMap path_map_risk_grid(const PathMap& map, const std::vector<MovableObstacle>& movable,
                               const PathBenchParams& params, const RiskParams& risk) {
  RiskGridMap grid(map.static_cells.width(), map.static_cells.height(), 1.0, Vec2::Zero(), risk);
  // Lazy: R-A* reads a fraction of the cells, and every cell it reads is bit
  // for bit the eager value (risk_grid_map.hpp).
  grid.set_lazy();
  for (const RiskSource& s : path_map_risk_sources(map, movable, params)) grid.add_source(s);
  return grid;
}

GridPath RAStarStepPlanner::plan(const StepWorld& w) {
  const std::vector<MovableObstacle>& movable = *w.movable;
  if (!built_) {
    risk_ = path_map_risk_grid(*w.map, {}, bench_, risk_params_);
    block_ids_.clear();
    block_last_.clear();
    for (const MovableObstacle& o : movable) {
      block_last_.push_back(block_risk_source(o, bench_));
      block_ids_.push_back(risk_.add_source(block_last_.back()));
    }
    built_ = true;
  }
  std::vector<DynamicObstacleState> dynamic;
  for (size_t i = 0; i < movable.size(); ++i) {
    const RiskSource s = block_risk_source(movable[i], bench_);
    if (!same_source(s, block_last_[i])) {
      risk_.update_source(block_ids_[i], s);
      block_last_[i] = s;
    }
    if (movable[i].moving) dynamic.push_back({s.position, s.velocity});
  }
  const RAStarResult r = search_.search(*w.occupancy, risk_, dynamic, w.agent, w.map->goal);
  // The experiment compares path lengths, whatever R-A* minimised.
  GridPath out = r;
  if (r.status == SearchStatus::Found) out.cost = r.length;
  return out;
}

}  // namespace ranav
