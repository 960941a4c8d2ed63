// The parameter table and registry entry of a local-planner variant: one
// flat key space per planner (planner.<name>.<key>), listing only the keys
// the variant uses, with EGO's released defaults for the shared machinery.
#pragma once
#include <string>

#include "common/params.hpp"
#include "planning/local_planner.hpp"
#include "planning/planner.hpp"

namespace ranav {

/// A variant with its parameters, as one describable struct.
struct LocalPlannerConfig {
  LocalPlannerParams params;
  LocalPlannerVariant variant;
  explicit LocalPlannerConfig(LocalPlannerVariant v) : variant(std::move(v)) {}
  /// The variant's keys (the semantic and risk keys only where they are used).
  void describe(ParamTable& t);
};

/// The registry entry of a variant; `summary` names the paper it implements.
PlannerInfo local_planner_info(const LocalPlannerVariant& variant, const std::string& summary);

}  // namespace ranav
