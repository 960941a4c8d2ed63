#include "baselines/astar/astar_planner.hpp"

namespace ranav {

GridPath AStarPlanner::search(const Grid2D<uint8_t>& grid, Cell start, Cell goal) {
  return search_.search(grid, start, goal, CellRule::Occupancy);
}

PlannerInfo astar_planner_info() {
  return grid_planner_info<AStarPlannerParams, AStarPlanner>(
      "astar",
      "A* (Hart, Nilsson & Raphael 1968) from scratch on every scan on the inflated occupancy grid; "
      "shortcut path, B-spline, time reallocation");
}

}  // namespace ranav
