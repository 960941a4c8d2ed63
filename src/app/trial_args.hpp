// Options shared by the commands that run trials (run, bench, sweep).
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "app/batch.hpp"
#include "plugin/external_planners.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

struct TrialArgs {
  int trials = -1;
  uint64_t seed = 1;
  int jobs = 1;
  std::vector<std::string> sets;
  std::string out;
  bool resume = false;
  std::string shard;  // "K/N"; empty = from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT, else 0/1
  bool isolate = false;       // --isolate: each trial in a child process
  IsolationLimits isolation;  // --child-mem-mb, --child-cpu-s, --child-wall-s
  std::string trace_dir;      // --trace (ranav run only): folder of per-scan trace files
  ExecLimits exec;            // --call-timeout-s, --trial-timeout-s (exec: planners)
};

/// Adds --trials, --seed, --jobs, --set, --out, --resume, --shard, --isolate,
/// --child-mem-mb and --child-cpu-s to `cmd`.
void add_trial_options(CLI::App* cmd, TrialArgs& args, const std::string& default_out);

/// Each path as given, or for a folder its *.json files in name order.
/// Throws InputError for a folder without any.
std::vector<std::string> expand_scenario_paths(const std::vector<std::string>& paths);

/// Loads and validates every scenario once per parameter set (the --set
/// overrides first, then the set's values). An empty `param_sets` means one
/// variant per scenario with no swept parameters.
std::vector<ScenarioVariant> load_variants(const std::vector<std::string>& paths,
                                           const std::vector<std::string>& sets,
                                           const std::vector<nlohmann::json>& param_sets);

/// The Cartesian product of `--grid key=v1,v2,...` arguments, in argument order.
std::vector<nlohmann::json> grid_product(const std::vector<std::string>& grids);

/// Parses "K/N", or takes the shard from Slurm's array variables when `text` is empty.
std::pair<int, int> parse_shard(const std::string& text);

/// Throws InputError when variants x planners x trials (-1: each scenario's
/// trials.count) exceeds kMaxBatchTrials.
void check_batch_size(const std::vector<ScenarioVariant>& variants, size_t planners, int trials);

/// Runs the batch, prints the table and where the files went; returns the exit
/// code. `planners` may name external planners (plugin:..., exec:...).
int run_and_report(const std::vector<ScenarioVariant>& variants,
                   const std::vector<std::string>& planners, const TrialArgs& args,
                   const nlohmann::json& describe);

/// The command line as one string, for provenance.
std::string joined_command_line();
void set_command_line(int argc, char** argv);

}  // namespace ranav
