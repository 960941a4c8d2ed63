// The trial loop: one scenario, one planner, one trial index, start to end.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "metrics/trial_record.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// Settings of the loop itself (not of the world or the planner).
struct TrialOptions {
  uint64_t master_seed = 1;
  std::string trace_dir;  // when not empty, per-frame records are written there
};

/// Draws trial `trial_index` of `scenario` (its randomize block applied),
/// flies `planner_name` through it and returns the record. Deterministic:
/// the same inputs give a bit-identical trajectory_hash. Never throws for a
/// planner's fault: exceptions and NaNs become an `error` outcome.
TrialRecord run_trial(const Scenario& scenario, const std::string& planner_name, int trial_index,
                      const TrialOptions& options);

}  // namespace ranav
