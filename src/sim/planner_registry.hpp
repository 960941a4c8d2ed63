// Every planner the trial loop can fly, by name.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planning/planner.hpp"

namespace ranav {

/// All planners, sorted by name.
const std::vector<PlannerInfo>& planner_registry();

/// The planner called `name`; throws InputError listing the known names, with
/// a did-you-mean suggestion.
const PlannerInfo& find_planner(const std::string& name);

/// The planner `name` for trial `trial_index`, made from its planner.<name>
/// parameters; their fault_* keys (the test facility of sim/fault_injection.hpp)
/// are taken out and honoured. Throws InputError for an unknown planner or a
/// bad parameter.
std::unique_ptr<Planner> make_planner(const std::string& name, const nlohmann::json& params, int trial_index);

}  // namespace ranav
