#include "baselines/dstar/dstar_planner.hpp"

namespace ranav {

GridPath DStarPlanner::search(const Grid2D<uint8_t>& grid, Cell start, Cell goal) {
  if (!dstar_ || dstar_->goal() != goal) {
    dstar_ = std::make_unique<DStarLite>(grid, start, goal, CellRule::Occupancy, search_params_);
  } else if (dstar_->start() != start) {
    dstar_->move_start(start);
  }
  return dstar_->replan();
}

void DStarPlanner::on_reset(const Grid2D<uint8_t>& grid, Cell start, Cell goal) {
  // The search on the empty grid has not run yet (only the goal is queued),
  // so the first scan's changes followed by replan() give the same search as
  // a D* Lite made from the grid of the first scan.
  dstar_.reset();
  if (grid.in_bounds(start) && grid.in_bounds(goal))
    dstar_ = std::make_unique<DStarLite>(grid, start, goal, CellRule::Occupancy, search_params_);
}

void DStarPlanner::on_map_changed(const std::vector<CellChange>& changes) {
  if (dstar_ && !changes.empty()) dstar_->update_cells(changes);
}

PlannerInfo dstar_planner_info() {
  return grid_planner_info<DStarPlannerParams, DStarPlanner>(
      "dstar",
      "D* Lite (Koenig & Likhachev 2002), repaired incrementally with the changed cells of the inflated "
      "occupancy grid; shortcut path, B-spline, time reallocation");
}

}  // namespace ranav
