#include "pathbench/dynamic_episode.hpp"

#include <algorithm>

#include "pathbench/path_metrics.hpp"

namespace ranav {
namespace {

bool in_block(const Cell& c, const std::vector<MovableObstacle>& movable, int w, int h) {
  for (const MovableObstacle& o : movable)
    for (const Cell& b : o.occupied(w, h))
      if (b == c) return true;
  return false;
}

void trigger(std::vector<MovableObstacle>& movable, const Cell& agent, const PathBenchParams& p, int step) {
  const Vec2 a = unit_cell_center(agent);
  for (MovableObstacle& o : movable) {
    if (o.moving || o.distance_to(a) > p.d_safe) continue;
    o.moving = true;
    o.velocity = Vec2(p.velocity_x, p.velocity_y);
    o.trigger_step = step;
  }
}

}  // namespace

EpisodeResult run_static(const PathMap& map, StepPlanner& planner) {
  planner.reset();
  Grid2D<uint8_t> occ = occupancy_of(map, map.movable);
  occ[map.start] = 0;
  StepWorld w;
  w.map = &map;
  w.movable = &map.movable;
  w.occupancy = &occ;
  w.agent = map.start;
  const GridPath path = planner.plan(w);
  EpisodeResult r;
  r.expansions = path.expansions;
  r.reached = path.status == SearchStatus::Found;
  if (!r.reached) return r;
  r.cells = path.cells;
  r.length = path_length(path.cells);
  r.min_dist = min_distance(path.cells, map.movable);
  for (const Cell& c : path.cells)
    if (in_block(c, map.movable, occ.width(), occ.height())) ++r.collision_steps;
  return r;
}

EpisodeResult run_dynamic(const PathMap& map, const PathBenchParams& params, StepPlanner& planner) {
  planner.reset();
  const int w = map.static_cells.width();
  const int h = map.static_cells.height();
  std::vector<MovableObstacle> movable = map.movable;
  Cell agent = map.start;
  EpisodeResult r;
  r.cells.push_back(agent);
  r.min_dist = min_distance(agent, movable);
  trigger(movable, agent, params, 0);

  auto record = [&] {
    r.min_dist = std::min(r.min_dist, min_distance(agent, movable));
    if (in_block(agent, movable, w, h)) ++r.collision_steps;
  };
  for (int step = 0; step < params.step_cap && agent != map.goal; ++step) {
    Grid2D<uint8_t> occ = occupancy_of(map, movable);
    occ[agent] = 0;
    StepWorld world;
    world.map = &map;
    world.movable = &movable;
    world.occupancy = &occ;
    world.agent = agent;
    world.step = step;
    const GridPath path = planner.plan(world);
    r.expansions += path.expansions;
    ++r.steps;
    if (path.status == SearchStatus::Found && path.cells.size() >= 2) {
      agent = path.cells[1];
      r.cells.push_back(agent);
    } else {
      ++r.waits;
    }
    record();
    trigger(movable, agent, params, step + 1);
    for (MovableObstacle& o : movable)
      if (o.moving) o.offset += o.velocity;
    record();
  }
  r.reached = agent == map.goal;
  r.length = path_length(r.cells);
  for (const MovableObstacle& o : movable)
    if (o.trigger_step >= 0 && (r.first_trigger_step < 0 || o.trigger_step < r.first_trigger_step))
      r.first_trigger_step = o.trigger_step;
  r.final_movable = movable;
  return r;
}

}  // namespace ranav
