// Runs many trials (scenarios x planners x trial indices) on worker threads and
// writes the results folder: trials.jsonl (appended as trials end, rewritten
// in canonical order at the end), summary.csv, table.md and provenance.json.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "metrics/summary.hpp"
#include "metrics/trial_record.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

struct BatchOptions {
  int trials = -1;  // per scenario x planner; -1 = each scenario's trials.count
  int jobs = 1;     // worker threads; records are identical for any value
  uint64_t seed = 1;
  std::string out_dir;
  bool resume = false;  // skip trials whose key is already in out_dir/trials.jsonl
  std::vector<std::string> sets;  // the --set arguments, for provenance
  std::string command_line;       // for provenance
};

struct BatchResult {
  std::vector<TrialRecord> records;  // canonical order
  std::vector<SummaryRow> rows;
  int ran = 0;      // trials run by this invocation
  int skipped = 0;  // trials found finished (--resume)
};

/// Checks that every planner exists and accepts its parameters from each
/// scenario's `planner` block; throws InputError otherwise.
void check_planners(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners);

/// Runs the batch and writes the results folder.
BatchResult run_batch(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners,
                      const BatchOptions& options);

/// Splits "a,b,c" into its non-empty parts.
std::vector<std::string> split_list(const std::string& s);

}  // namespace ranav
