// `ego`: the EGO-Planner baseline (X. Zhou, Z. Wang, H. Ye, C. Xu, F. Gao,
// "EGO-Planner: An ESDF-free Gradient-based Local Planner for Quadrotors",
// IEEE RA-L 6(2), 2021), in 2-D with its released defaults
// (shared/notes/ego-planner.md): obstacle-blind front end, {p, v} anchor
// pairs, rebound, refinement with time reallocation, the replanning FSM with
// its 20 Hz safety check. Occupancy only (the box around the robot cleared
// and re-marked per scan), no semantics, no prediction. Its known defects are
// fixed: A* re-queues improved nodes, expansion caps replace wall-clock
// limits, and the emergency stop brakes at a_max.
#pragma once
#include "planning/local_planner.hpp"
#include "planning/planner.hpp"

namespace ranav {

/// The variant of `ego` in the shared local planner.
LocalPlannerVariant ego_variant();

/// The registry entry of `ego`.
PlannerInfo ego_planner_info();

}  // namespace ranav
