// Failure analysis: what the robot hit, per scenario x planner x parameter
// set, so that a reader can go from a success rate to the trials behind it.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"

namespace ranav {

/// Collisions with one kind of obstacle: its class and whether it had been standing.
struct CollisionGroup {
  std::string hit_class;      // semantic class ("person", "building", ..., "bounds")
  bool was_standing = false;  // a sudden start hit before or just after it began to walk
  int count = 0;
  std::vector<int> trials;            // trial indices, ascending
  std::vector<std::string> obstacles; // distinct obstacle ids hit, sorted
  std::vector<int> obstacle_counts;   // collisions with each of `obstacles`
};

/// All non-successful trials of one scenario x planner x parameter set.
struct FailureAnalysisRow {
  std::string scenario;
  std::string planner;
  nlohmann::json params = nlohmann::json::object();  // record field extra.params
  int trials = 0;
  int collisions = 0;
  std::vector<CollisionGroup> groups;  // sorted by class, then standing before walking
  std::vector<int> timeout_trials, failure_trials, error_trials, crash_trials;  // ascending
};

/// Groups `records` by (scenario, planner, params) in sorted order and counts
/// the collisions by (class, was_standing), listing the trial ids.
std::vector<FailureAnalysisRow> analyse_failures(const std::vector<TrialRecord>& records);

/// Markdown: one table row per (scenario, planner, class, standing) with the
/// count, the obstacles hit (with their counts) and the trial ids, then the
/// timeouts, failures, errors and crashes.
std::string failure_analysis_markdown(const std::vector<FailureAnalysisRow>& rows);

}  // namespace ranav
