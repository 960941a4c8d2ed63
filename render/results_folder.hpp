// A results folder as the renderer uses it (read with
// sim/results_folder.hpp): its trials found by key, and the deterministic
// re-simulation of one of them with a TraceRecorder.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"
#include "render/render_params.hpp"
#include "render/trial_trace.hpp"
#include "scenario/scenario.hpp"
#include "sim/results_folder.hpp"

namespace ranav {

/// SCENARIO:PLANNER:INDEX (split at the last two colons).
struct TrialKey {
  std::string scenario, planner;
  int index = 0;
};
/// Parses a --trial argument; throws InputError.
TrialKey parse_trial_key(const std::string& text);

/// Raised when a re-simulated trial's trajectory_hash differs from its record:
/// a determinism bug, not an input error.
struct DeterminismError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The variant called `scenario` (with swept values `params` when the run
/// swept it; null = the only one). Throws InputError when none or several match.
const ResultsVariant& find_variant(const ResultsFolder& folder, const std::string& scenario,
                                   const nlohmann::json* params);

/// The record of (variant, planner, index), or null.
const TrialRecord* find_record(const ResultsFolder& folder, const ResultsVariant& variant,
                               const std::string& planner, int index);

/// Re-simulates trial `index` of `variant` with `planner` and records its
/// trace. When `expected` is given its trajectory_hash must match, else
/// DeterminismError.
TrialTrace resimulate(const ResultsVariant& variant, uint64_t master_seed, const std::string& planner, int index,
                      const RenderParams& params, const TrialRecord* expected);

}  // namespace ranav
