// Every planner the trial loop can fly, by name.
#pragma once
#include <string>
#include <vector>

#include "planning/planner.hpp"

namespace ranav {

/// All planners, sorted by name.
const std::vector<PlannerInfo>& planner_registry();

/// The planner called `name`; throws InputError listing the known names, with
/// a did-you-mean suggestion.
const PlannerInfo& find_planner(const std::string& name);

}  // namespace ranav
