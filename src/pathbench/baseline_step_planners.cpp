#include "pathbench/baseline_step_planners.hpp"

namespace ranav {

GridPath AStarStepPlanner::plan(const StepWorld& w) {
  return search_.search(*w.occupancy, w.agent, w.map->goal, CellRule::Occupancy);
}

GridPath DStarStepPlanner::plan(const StepWorld& w) {
  if (!dstar_) {
    dstar_ = std::make_unique<DStarLite>(*w.occupancy, w.agent, w.map->goal, CellRule::Occupancy, params_);
    return dstar_->replan();
  }
  const Grid2D<uint8_t>& old = dstar_->grid();
  const Grid2D<uint8_t>& now = *w.occupancy;
  changes_.clear();
  for (size_t i = 0; i < now.size(); ++i)
    if (now.at_index(i) != old.at_index(i)) changes_.push_back({now.cell_of(i), now.at_index(i)});
  // Koenig & Likhachev's order: the robot moves, then the changed edges are updated.
  if (w.agent != dstar_->start()) dstar_->move_start(w.agent);
  if (!changes_.empty()) dstar_->update_cells(changes_);
  return dstar_->replan();
}

}  // namespace ranav
