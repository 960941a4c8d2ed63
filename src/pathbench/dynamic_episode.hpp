// The dynamic environment of the path-search experiment: an agent executes its
// plan one cell per step and replans every step; a movable block starts moving
// when the agent comes within d_safe of it.
//
// One step k = 0, 1, ...:
//   1. the planner plans from the agent's cell on the world as it is now (the
//      agent's own cell is always free in the planner's occupancy) and the
//      agent moves to the path's second cell; with no path it waits in place;
//   2. every block still standing whose nearest cell centre is within d_safe
//      of the agent's new cell centre is triggered: it gets the velocity
//      (velocity_x, velocity_y) and trigger_step = k + 1, the number of agent
//      moves made (a block within d_safe of the start is triggered before
//      step 0 with trigger_step = 0);
//   3. every moving block advances by its velocity (exact, see MovableObstacle);
//   4. distance and collision are recorded both after 1 (agent moved) and after
//      3 (blocks moved). A collision is the agent's cell being one of a block's
//      occupied cells; the episode goes on after a collision.
// The episode ends when the agent reaches the goal or after step_cap steps.
#pragma once
#include <vector>

#include "pathbench/pathbench_params.hpp"
#include "pathbench/path_map.hpp"
#include "pathbench/step_planner.hpp"

namespace ranav {

/// The outcome of one planner on one map in one environment.
struct EpisodeResult {
  bool reached = false;        // static: a path was found; dynamic: the agent reached the goal
  double length = 0.0;         // static: planned length; dynamic: executed length
  double min_dist = 0.0;       // to the movable blocks (at their positions at each instant)
  int collision_steps = 0;     // instants at which the agent's cell was a block cell
  int steps = 0;               // dynamic: steps taken (including waits)
  int waits = 0;               // dynamic: steps with no path (agent stayed)
  int first_trigger_step = -1; // dynamic: first block trigger, -1 if none
  long expansions = 0;         // summed over all planning calls
  std::vector<Cell> cells;     // static: planned path; dynamic: executed cells
  std::vector<MovableObstacle> final_movable;  // dynamic: the blocks at the end (for figures)
  bool collided() const { return collision_steps > 0; }
};

/// Plans once from start on the static world (blocks standing at home).
EpisodeResult run_static(const PathMap& map, StepPlanner& planner);

/// Runs the dynamic episode described above.
EpisodeResult run_dynamic(const PathMap& map, const PathBenchParams& params, StepPlanner& planner);

}  // namespace ranav
