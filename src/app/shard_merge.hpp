// Reading the results folders that `ranav merge` joins: each folder's
// provenance.json and trials.jsonl, checked to belong to one batch and to hold
// every job of its job list exactly once. Everything read here was written by
// someone else's run and may be damaged: problems are InputErrors naming the
// folder, the file and the line.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"

namespace ranav {

struct MergedShards {
  nlohmann::json config;   // the batch's configuration, from the first folder's provenance
  uint64_t master_seed = 0;
  std::vector<TrialRecord> records;  // every job once, in folder order
};

/// DIR/provenance.json, checked to be a provenance file written by ranav
/// (an object with an object "config" and an unsigned "master_seed").
nlohmann::json read_provenance(const std::string& dir);

/// Reads the folders and checks that together they hold every job of the
/// batch exactly once (no duplicate, missing or foreign record).
MergedShards read_shards(const std::vector<std::string>& dirs);

}  // namespace ranav
