#include "baselines/ego/ego_planner.hpp"

#include "planning/local_planner_config.hpp"

namespace ranav {

LocalPlannerVariant ego_variant() {
  LocalPlannerVariant v;
  v.name = "ego";
  return v;
}

PlannerInfo ego_planner_info() {
  return local_planner_info(ego_variant(),
                            "EGO-Planner baseline, released defaults, 2-D (Zhou et al., RA-L 2021)");
}

}  // namespace ranav
