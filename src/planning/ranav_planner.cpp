#include "planning/ranav_planner.hpp"

#include "planning/local_planner_config.hpp"

namespace ranav {

LocalPlannerVariant ranav_variant() {
  LocalPlannerVariant v;
  v.name = "ranav";
  v.semantic = true;
  v.risk_front_end = true;
  v.shift_eq13 = true;
  v.risk_term = true;
  return v;
}

LocalPlannerVariant ranav_rastar_variant() {
  LocalPlannerVariant v;
  v.name = "ranav-rastar";
  v.semantic = true;
  v.risk_front_end = true;
  return v;
}

PlannerInfo ranav_planner_info() {
  return local_planner_info(ranav_variant(),
                            "RA-Nav (full): R-A* front end, eq. 13 shift, rebound back-end with Jr "
                            "(RA-Nav paper, Section V)");
}

PlannerInfo ranav_rastar_planner_info() {
  return local_planner_info(ranav_rastar_variant(),
                            "RA-Nav ablation 'only R-A*': R-A* front end, EGO back-end, no risk "
                            "terms (RA-Nav paper, Section VI)");
}

}  // namespace ranav
