// Runs many trials (scenario variants x planners x trial indices) on worker
// threads and writes the results folder: trials.jsonl (appended as trials
// end, rewritten in canonical order at the end), summary.csv, table.md and
// provenance.json. A variant is a scenario with one parameter set of a sweep
// applied; a plain run has one variant per scenario with no parameters.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/isolated_trials.hpp"
#include "metrics/summary.hpp"
#include "metrics/trial_record.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// A scenario with the swept values of one parameter set applied.
struct ScenarioVariant {
  Scenario scenario;
  nlohmann::json params = nlohmann::json::object();  // swept key -> value ({} when not sweeping)
};

struct BatchOptions {
  int trials = -1;  // per variant x planner; -1 = each scenario's trials.count
  int jobs = 1;     // worker threads; records are identical for any value
  uint64_t seed = 1;
  std::string out_dir;
  bool resume = false;  // skip trials whose key is already in out_dir/trials.jsonl
  int shard_index = 0;  // run the jobs whose canonical index = shard_index (mod shard_count)
  int shard_count = 1;
  bool isolate = false;       // each trial in a child process (app/isolated_trials.hpp)
  IsolationLimits isolation;  // the caps of those children
  /// When not empty, each trial's scan trace (sim/scan_trace.hpp) is written
  /// to trace_dir/<scenario>_<planner>_<trial>.trace.jsonl.
  std::string trace_dir;
  nlohmann::json describe = nlohmann::json::object();  // command-level settings for provenance
  std::string command_line;                            // for provenance
};

/// One trial to run; `index` is its place in the canonical (sorted) job list.
struct BatchJob {
  size_t variant = 0;
  std::string planner;
  int trial = 0;
  size_t index = 0;
};

struct BatchResult {
  std::vector<TrialRecord> records;  // canonical order
  std::vector<SummaryRow> rows;
  int ran = 0;      // trials run by this invocation
  int skipped = 0;  // trials found finished (--resume)
};

/// The canonical job list: sorted by (scenario name, planner, params, trial),
/// the same whatever the thread count or shard.
std::vector<BatchJob> canonical_jobs(const std::vector<ScenarioVariant>& variants,
                                     const std::vector<std::string>& planners, int trials);

/// Checks that every planner exists and accepts its parameters from each
/// scenario's `planner` block; throws InputError otherwise.
void check_planners(const std::vector<ScenarioVariant>& variants, const std::vector<std::string>& planners);

/// Runs this shard of the batch and writes the results folder.
BatchResult run_batch(const std::vector<ScenarioVariant>& variants,
                      const std::vector<std::string>& planners, const BatchOptions& options);

/// Writes trials.jsonl, summary.csv and table.md for finished records.
std::vector<SummaryRow> write_results(const std::string& out_dir, std::vector<TrialRecord>& records);

/// Splits "a,b,c" into its non-empty parts.
std::vector<std::string> split_list(const std::string& s);

}  // namespace ranav
