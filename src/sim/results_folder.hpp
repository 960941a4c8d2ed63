// A results folder read back: provenance.json with the resolved scenarios
// and the master seed, and trials.jsonl. No drawing: the leaderboard and
// the renderer (render/results_folder.hpp) both read folders with it.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// One scenario of the run, with the swept values it was run with.
struct ResultsVariant {
  Scenario scenario;
  nlohmann::json params = nlohmann::json::object();
};

struct ResultsFolder {
  std::string dir;
  uint64_t master_seed = 1;
  std::vector<ResultsVariant> variants;
  std::vector<TrialRecord> records;
};

/// Reads DIR/provenance.json and DIR/trials.jsonl; throws InputError naming
/// the file (and the JSON pointer or line) when either is missing or malformed.
ResultsFolder read_results_folder(const std::string& dir);

}  // namespace ranav
