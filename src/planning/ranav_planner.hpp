// The RA-Nav planners (paper Section V): the shared local planner with
// RA-Nav's strategies.
//  - `ranav` (full): perception and risk map (occlusion corners on), R-A* on
//    the risk map to the local target, control points shifted along -grad R
//    (eq. 13), back-end Js + Jc + Jd + Jr (eq. 14, 19-20 corrected).
//  - `ranav-rastar` (the paper's "only R-A*" ablation): the R-A* front end
//    with EGO's back-end, no shift, no risk term.
#pragma once
#include "planning/local_planner.hpp"
#include "planning/planner.hpp"

namespace ranav {

/// The variant of `ranav`.
LocalPlannerVariant ranav_variant();
/// The variant of `ranav-rastar`.
LocalPlannerVariant ranav_rastar_variant();

/// Registry entries.
PlannerInfo ranav_planner_info();
PlannerInfo ranav_rastar_planner_info();

}  // namespace ranav
