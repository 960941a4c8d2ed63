// The trial loop: one scenario, one planner, one trial index, start to end.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "common/params.hpp"
#include "control/tracking_controller.hpp"
#include "metrics/trial_record.hpp"
#include "scenario/scenario.hpp"
#include "world/world.hpp"

namespace ranav {

class TrialObserver;

/// The message of an `error` record whose trial ran out of memory.
inline constexpr const char* kOutOfMemoryMessage = "out of memory (std::bad_alloc)";

/// Fixed rules of the loop (the same for every planner).
struct TrialLoopParams {
  /// A sudden-start obstacle hit before it walked, or less than this long
  /// after it began to walk, counts as standing (collided_was_standing).
  double standing_window_s = 1.0;
  /// The trial is a failure when the planner has produced no trajectory by then.
  double no_trajectory_timeout_s = 3.0;
  TrackingControllerParams controller;
  WorldParams world;
  void describe(ParamTable& t);
};

/// Settings of the loop itself (not of the world or the planner).
struct TrialOptions {
  uint64_t master_seed = 1;
  TrialLoopParams loop;
};

/// Draws trial `trial_index` of `scenario` (its randomize block applied),
/// flies `planner_name` through it and returns the record. Deterministic:
/// the same inputs give a bit-identical trajectory_hash. Never throws for a
/// planner's fault: exceptions, a non-finite reference or command, and
/// reaching trials.max_steps become an `error` outcome with its message
/// (kOutOfMemoryMessage for std::bad_alloc). Throws InputError for an unknown
/// planner, bad planner parameters or a bad scenario.
TrialRecord run_trial(const Scenario& scenario, const std::string& planner_name, int trial_index,
                      const TrialOptions& options);

/// The same, with `observer` (may be null) watching every step.
TrialRecord run_trial(const Scenario& scenario, const std::string& planner_name, int trial_index,
                      const TrialOptions& options, TrialObserver* observer);

}  // namespace ranav
